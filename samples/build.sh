#!/usr/bin/env bash
# Builds the sample gallery into samples/gallery/ (ignored by git): five structures of the seed and of
# tests/data/cifs/, six bare space groups, ten subperiodic groups (graphene's and MoS2's layer
# groups, a 4_1 rod, the seven friezes) and two monolayers drawn with their layer groups (MoS2 from its CIF,
# graphene from its POSCAR), each as .glb, .usdz and .html, plus the web profile's .glb,
# ITA's diagrams (.svg, docs/diagrams.md), thumbnails, the <model-viewer> example (embed/) and an index.html.
#   bash samples/build.sh                  # uses build/sgv (build it first: bash scripts/build.sh)
#   SGV=/path/to/sgv bash samples/build.sh --no-thumbs
# Formats that `sgv export` does not write yet are skipped, and the skip is reported (and listed in the index).
set -euo pipefail
cd "$(dirname "$0")/.."
root="$(pwd)"
sgv="${SGV:-$root/build/sgv}"
cifs="${SGV_CIFS:-$root/tests/data/cifs}"
out="$root/samples/gallery"
thumbs=1
[ "${1:-}" = "--no-thumbs" ] && thumbs=0
[ -x "$sgv" ] || { echo "samples: $sgv is missing: run bash scripts/build.sh first" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out"

# name | title | what to export (a group, or --cif FILE)
samples=(
  "diamond|Diamond, C|--cif $cifs/diamond_COD9008564.cif"
  "rock-salt|Rock salt, NaCl|--cif $cifs/NaCl_halite_COD1000041.cif"
  "alpha-quartz|&alpha;-quartz, SiO<sub>2</sub>|--cif $cifs/alpha-quartz_P3121_COD1526860.cif"
  "graphite|Graphite 2H, C|--cif $cifs/graphite-2H_COD1200017.cif"
  "spinel|Spinel, MgAl<sub>2</sub>O<sub>4</sub>|--cif $cifs/spinel_MgAl2O4_origin2_COD9002741.cif"
  "p2_1c|P2<sub>1</sub>/c (14)|14"
  "pnma|Pnma (62)|62"
  "p4_2mnm|P4<sub>2</sub>/mnm (136)|136"
  "fd-3m|Fd<span style=\"text-decoration:overline\">3</span>m (227)|227"
  "ia-3d|Ia<span style=\"text-decoration:overline\">3</span>d (230)|230"
  "p6_3mmc|P6<sub>3</sub>/mmc (194)|194"
  "graphene-p6mmm|Graphene: layer group p6/mmm (80)|--layer-group 80 --cells 4,4"
  "mos2-p-6m2|MoS<sub>2</sub>: layer group p<span style=\"text-decoration:overline\">6</span>m2 (78)|--layer-group 78 --cells 4,4"
  "mos2-monolayer|MoS<sub>2</sub> monolayer (2DMatPedia CIF), layer group p<span style=\"text-decoration:overline\">6</span>m2 (78)|--cif $root/tests/data/layers/standata/MoS2-2dm-3150.cif --layer --cells 4,4"
  "graphene-monolayer|Graphene monolayer (POSCAR), layer group p6/mmm (80)|--poscar $root/tests/data/poscar/standata/graphene-2dm-3993.poscar --layer --cells 4,4"
  "rod-p4_1|Rod group p4<sub>1</sub> (24)|--rod-group 24 --cells 6"
  "frieze-p1|Frieze group p1 (1)|--frieze-group 1 --cells 6"
  "frieze-p2|Frieze group p2 (2)|--frieze-group 2 --cells 6"
  "frieze-p1m1|Frieze group p1m1 (3)|--frieze-group 3 --cells 6"
  "frieze-p11m|Frieze group p11m (4)|--frieze-group 4 --cells 6"
  "frieze-p11g|Frieze group p11g (5)|--frieze-group 5 --cells 6"
  "frieze-p2mm|Frieze group p2mm (6)|--frieze-group 6 --cells 6"
  "frieze-p2mg|Frieze group p2mg (7)|--frieze-group 7 --cells 6"
)

skipped=()
made=()
# export NAME EXT [extra options...] -- ARGS: one file; a format sgv does not know yet is skipped loudly.
export_one() {
  local file="$1"; shift
  local err
  if err="$("$sgv" export "$@" -o "$out/$file" 2>&1 >/dev/null)"; then
    made+=("$file")
    return 0
  fi
  case "$err" in
    *"unknown output extension"*|*"not implemented"*|*"--cif"*"not"*|*"The following argument was not expected"*|*"not expected"*)
      echo "samples: SKIPPED $file: $err" >&2
      skipped+=("$file: $err")
      return 0 ;;
  esac
  echo "samples: sgv export $* -o $file failed: $err" >&2
  exit 1
}

for s in "${samples[@]}"; do
  IFS='|' read -r name title what <<<"$s"
  # shellcheck disable=SC2086  # $what is one group or "--cif FILE"
  export_one "$name.glb" $what
  export_one "$name.html" $what
  export_one "$name.usdz" $what
  export_one "$name-web.glb" $what --profile web
  case "$what" in
    --rod-group*) ;;  # a rod has no .svg diagram (docs/subperiodic.md)
    *) export_one "$name.svg" ${what%% --cells*} ;;
  esac
done

# The <model-viewer> example, with model-viewer and the Draco decoder beside it (docs/embedding.md).
bash samples/embed/assemble.sh "$out/embed"

if [ "$thumbs" = 1 ]; then
  jobs=()
  for s in "${samples[@]}"; do
    IFS='|' read -r name _ _ <<<"$s"
    [ -f "$out/$name.html" ] && jobs+=("$out/$name.html" "$out/thumbs/$name.png")
  done
  if [ ${#jobs[@]} -gt 0 ]; then
    node samples/screenshot.mjs --canvas --size 1000x700 "${jobs[@]}"
  fi
fi

size() { [ -f "$1" ] && numfmt --to=si --suffix=B "$(stat -c %s "$1")" || true; }
{
  cat <<'EOF'
<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>sgv sample gallery</title>
<style>
  body { margin: 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; color: #1d2430; background: #f6f7f9; }
  main { max-width: 1180px; margin: 0 auto; padding: 24px; }
  h1 { margin: 0 0 4px; font-size: 28px; } p { color: #5b6576; margin: 0 0 18px; }
  .grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(260px, 1fr)); gap: 14px; }
  .card { background: #fff; border: 1px solid #dfe3ea; border-radius: 10px; overflow: hidden; display: flex; flex-direction: column; }
  .card img, .card .noimg { width: 100%; aspect-ratio: 10 / 7; object-fit: cover; background: #f6f7f9; display: block; }
  .card h2 { margin: 10px 12px 4px; font-size: 17px; }
  .card ul { list-style: none; margin: 0 12px 12px; padding: 0; display: flex; flex-wrap: wrap; gap: 6px 12px; font-size: 14px; }
  .card small { color: #5b6576; }
  a { color: #1f5fbf; text-decoration: none; } a:hover { text-decoration: underline; }
  .skipped { margin-top: 18px; color: #8a5a00; font-size: 14px; }
</style></head><body><main>
<h1>sgv sample gallery</h1>
<p>Each scene as a self-contained page (<b>.html</b>: open it anywhere, nothing is fetched), as glTF (<b>.glb</b>;
<b>web</b>: Draco-compressed, for web pages) and as <b>.usdz</b>. The <a href="embed/index.html?model=../fd-3m-web.glb">&lt;model-viewer&gt; example</a>
needs a web server: <code>cd samples/gallery &amp;&amp; python3 -m http.server</code>.</p>
<div class="grid">
EOF
  for s in "${samples[@]}"; do
    IFS='|' read -r name title _ <<<"$s"
    echo "<div class=\"card\">"
    if [ -f "$out/thumbs/$name.png" ]; then
      echo "<a href=\"$name.html\"><img src=\"thumbs/$name.png\" alt=\"\" loading=\"lazy\"></a>"
    else
      echo "<div class=\"noimg\"></div>"
    fi
    echo "<h2>$title</h2><ul>"
    for f in "$name.html" "$name.glb" "$name-web.glb" "$name.usdz" "$name.svg"; do
      [ -f "$out/$f" ] && echo "<li><a href=\"$f\">${f#"$name"}</a> <small>$(size "$out/$f")</small></li>"
    done
    [ -f "$out/$name-web.glb" ] && echo "<li><a href=\"embed/index.html?model=../$name-web.glb\">model-viewer</a></li>"
    echo "</ul></div>"
  done
  echo "</div>"
  if [ ${#skipped[@]} -gt 0 ]; then
    echo "<p class=\"skipped\">Not built (this sgv does not write them yet):</p><ul class=\"skipped\">"
    for k in "${skipped[@]}"; do echo "<li>$(printf '%s' "$k" | sed 's/&/\&amp;/g; s/</\&lt;/g')</li>"; done
    echo "</ul>"
  fi
  echo "</main></body></html>"
} >"$out/index.html"

echo "samples: ${#made[@]} files in $out (open $out/index.html)"
if [ ${#skipped[@]} -gt 0 ]; then
  echo "samples: SKIPPED ${#skipped[@]} files, formats or inputs this sgv does not handle yet:" >&2
  printf '  %s\n' "${skipped[@]}" >&2
fi
