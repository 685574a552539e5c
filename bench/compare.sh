#!/usr/bin/env bash
# Measures sgv side by side with its peers, in one run on this machine, and prints the machine and one markdown
# table:
#   bash bench/compare.sh > table.md      (progress goes to stderr; takes a few minutes)
# Needs build/sgv and build/sgv-bench (cmake --build build) and the npm tools (scripts/install-deps.sh, npm ci).
# Timings are wall-clock on a shared machine: read them as figures of this run, not as limits; the load average
# is printed with them.
set -euo pipefail
cd "$(dirname "$0")/.."
SGV=./build/sgv
BENCH=./build/sgv-bench
NACL=${NACL:-tests/data/cifs/NaCl_halite_COD1000041.cif}
for f in "$SGV" "$BENCH" "$NACL"; do
  [ -e "$f" ] || { echo "compare.sh: missing $f (build first: cmake --build build)" >&2; exit 1; }
done
command -v node >/dev/null || { echo "compare.sh: node is needed" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Wall clock without forking (bash 5 $EPOCHREALTIME, microseconds): a `date` per run would cost more than a
# small group's export. Use as  t0=${EPOCHREALTIME/./}; ...; t=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))  (ms).
load() { cut -d' ' -f1-3 /proc/loadavg; }
load_start=$(load)

echo "Running sgv-bench (generation vs gemmi and spglib, elements, exports in one process) ..." >&2
"$BENCH" --json --benchmark_min_time=1 --benchmark_filter=-_530 > "$tmp/bench.json" 2>/dev/null
# generation against its peers: 7 repetitions each, in random order, so that the load of the moment falls on
# all three alike; the figures are the medians
"$BENCH" --json --benchmark_filter=_530 --benchmark_repetitions=7 --benchmark_enable_random_interleaving=true \
  > "$tmp/bench530.json" 2>/dev/null
node -e "const f=require('fs'); const a=JSON.parse(f.readFileSync('$tmp/bench.json')); Object.assign(a, JSON.parse(f.readFileSync('$tmp/bench530.json'))); f.writeFileSync('$tmp/bench.json', JSON.stringify(a))"
fig() { node -e "const j=require('$tmp/bench.json'); const v=j['$1']; console.log(v===undefined?'n/a':(+v).toFixed(${2:-2}))"; }

echo "Exporting Fd-3m with all layers, 11 runs ..." >&2
times=()
for i in $(seq 11); do
  t0=${EPOCHREALTIME/./}; "$SGV" export 227 -o "$tmp/fd3m.glb"; times+=("$(( (${EPOCHREALTIME/./} - t0) / 1000 ))")
done
sorted=$(printf '%s\n' "${times[@]}" | sort -n)
fd3m_best=$(echo "$sorted" | head -1)
fd3m_median=$(echo "$sorted" | sed -n 6p)
fd3m_bytes=$(stat -c %s "$tmp/fd3m.glb")
# CPU time (user + sys) of the same export, the figure the load of the moment changes least: /usr/bin/time
# counts in 10 ms steps, so it times 20 runs in one shell and gives the mean per run (the shell's forks included)
/usr/bin/time -f "%U %S" -o "$tmp/cpu.txt" bash -c "for i in \$(seq 20); do '$SGV' export 227 -o '$tmp/fd3m.glb'; done"
fd3m_cpu=$(awk '{printf "%.1f", ($1 + $2) * 1000 / 20}' "$tmp/cpu.txt")
/usr/bin/time -f "%M" -o "$tmp/mem.txt" "$SGV" export 227 -o "$tmp/fd3m.glb"; fd3m_kb=$(cat "$tmp/mem.txt")
anims=$(node -e "const fs=require('fs');const b=fs.readFileSync('$tmp/fd3m.glb');const n=b.readUInt32LE(12);console.log(JSON.parse(b.subarray(20,20+n)).animations.length)")

echo "Exporting all 230 groups, one process each ..." >&2
slow_ms=0; slow_g=0
t_all=${EPOCHREALTIME/./}
for g in $(seq 230); do
  t0=${EPOCHREALTIME/./}; "$SGV" export "$g" -o "$tmp/g.glb"; t=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))
  if [ "$t" -gt "$slow_ms" ]; then slow_ms=$t; slow_g=$g; fi
done
all_ms=$(( (${EPOCHREALTIME/./} - t_all) / 1000 ))

echo "Web profile vs gltf-transform draco of the default file ..." >&2
"$SGV" export 227 -o "$tmp/fd3m-web.glb" --profile web
web_bytes=$(stat -c %s "$tmp/fd3m-web.glb")
t0=${EPOCHREALTIME/./}
npx --no-install gltf-transform draco "$tmp/fd3m.glb" "$tmp/fd3m-gt.glb" >/dev/null 2>&1
gt_ms=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))
gt_bytes=$(stat -c %s "$tmp/fd3m-gt.glb")
t0=${EPOCHREALTIME/./}; "$SGV" export 227 -o "$tmp/fd3m-web.glb" --profile web; web_ms=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))

echo "Supercells of rock salt (best of 3 each) ..." >&2
super_rows=""
prev_atoms=0; prev_ms=0
for n in 5 11 23 50 108; do  # 108: 10,218,313 atoms
  best=999999999; kb=0
  for i in 1 2 3; do
    t0=${EPOCHREALTIME/./}
    /usr/bin/time -f "%M %U %S" -o "$tmp/mem.txt" "$SGV" export --cif "$NACL" --cells "$n,$n,$n" --layers atoms \
      --profile web -o "$tmp/nacl.glb"
    t=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))
    if [ "$t" -lt "$best" ]; then
      best=$t; kb=$(cut -d' ' -f1 "$tmp/mem.txt"); cpu=$(awk '{printf "%d", ($2 + $3) * 1000}' "$tmp/mem.txt")
    fi
  done
  bytes=$(stat -c %s "$tmp/nacl.glb")
  atoms=$(node -e "const fs=require('fs');const b=fs.readFileSync('$tmp/nacl.glb');const n=b.readUInt32LE(12);const j=JSON.parse(b.subarray(20,20+n));let c=0;for(const x of j.nodes)if(/^atoms /.test(x.name||'')&&x.extensions)c+=j.accessors[x.extensions.EXT_mesh_gpu_instancing.attributes.TRANSLATION].count;console.log(c)")
  # the machine's own time for writing the same number of bytes to the same disk, fsync'ed (best of 3)
  wbest=999999999
  for i in 1 2 3; do
    t0=${EPOCHREALTIME/./}; head -c "$bytes" /dev/zero > "$tmp/zero.bin"; sync "$tmp/zero.bin"; w=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))
    [ "$w" -lt "$wbest" ] && wbest=$w
    rm -f "$tmp/zero.bin"
  done
  [ "$wbest" -lt 1 ] && wbest=1
  limit_mb=$(( 2 * bytes / 1048576 + 50 ))
  ratio=$(echo "scale=1; $best / $wbest" | bc)
  if [ "$prev_atoms" -gt 0 ]; then
    slope="$(echo "scale=0; ($best - $prev_ms) * 1000000 / ($atoms - $prev_atoms)" | bc) ns/atom since the previous size"
  else
    slope="(startup and fixed scene)"
  fi
  super_rows+="| supercell ${n}x${n}x${n}, ${atoms} atoms, web | ${best} ms (CPU ${cpu} ms), peak $((kb / 1024)) MB (limit ${limit_mb} MB), $((bytes / 1024)) KiB; ${slope} | writing the same bytes (fsync): ${wbest} ms, sgv = ${ratio}x |"$'\n'
  prev_atoms=$atoms; prev_ms=$best
done

echo "The page in headless Chromium (SwiftShader) beside <model-viewer> on the same .glb (bench/page.mjs) ..." >&2
page_rows=""
if [ -x /usr/bin/chromium ]; then
  bash samples/embed/assemble.sh "$tmp/site"
  for g in 227 14; do
    "$SGV" export "$g" -o "$tmp/site/g$g.html"; "$SGV" export "$g" -o "$tmp/site/g$g.glb"
  done
  node bench/page.mjs "$tmp/site" g227.html:g227.glb g14.html:g14.glb > "$tmp/page.json"
  page_rows=$(node -e "
    for (const l of require('fs').readFileSync('$tmp/page.json', 'utf8').trim().split('\\n')) {
      const r = JSON.parse(l); const g = r.page === 'g227.html' ? 'Fd-3m' : 'P2_1/c';
      console.log('| page ' + g + ': draw calls, first frame (navigation start to the first frame finished), orbiting | ' +
        r.calls + ' calls, ' + r.triangles + ' triangles; first frame ' + r.firstFrameMs + ' ms (CPU ' + r.firstFrameCpuMs +
        ' ms); orbit ' + r.orbitFps + ' fps (' + r.orbitCpuMsPerFrame + ' ms CPU per frame) | <model-viewer>, same .glb: first frame ' +
        r.modelViewerFirstFrameMs + ' ms (CPU ' + r.modelViewerFirstFrameCpuMs + ' ms); orbit ' + r.modelViewerOrbitFps + ' fps |');
    }")
fi

echo "Blender's glTF import of the default Fd-3m file (bench/blender_import.py) ..." >&2
blender_rows=""
if command -v blender >/dev/null; then
  "$SGV" export 227 -o "$tmp/fd3m.glb"
  b=$(blender -b --factory-startup --python bench/blender_import.py -- "$tmp/fd3m.glb" 2>/dev/null | grep '^blender_import')
  t0=${EPOCHREALTIME/./}; blender -b --factory-startup --python-expr pass >/dev/null 2>&1
  bstart=$(( (${EPOCHREALTIME/./} - t0) / 1000 ))
  read -r _ _ bcpu bwall bobj bact bmesh <<<"$b"
  blender_rows="| Blender $(blender --version 2>/dev/null | head -1 | cut -d' ' -f2) import of the default Fd-3m file (bpy.ops.import_scene.gltf) | ${bcpu} ms CPU, ${bwall} ms wall; ${bobj} objects, ${bact} actions, ${bmesh} meshes | Blender's own start and quit (--factory-startup, no file): ${bstart} ms wall |"$'\n'
fi

batch_rows=""
if [ -x ./build/sgv-gemmi-read ]; then
  echo "Whole directories: sgv batch vs one process per file vs gemmi's read (bench/batch.sh) ..." >&2
  batch_rows=$(COPIES=${COPIES:-200} bash bench/batch.sh --rows)
fi

cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
echo "Machine: $(nproc) cores, ${cpu}; load average at start ${load_start}, at end $(load); $(date -u '+%Y-%m-%d %H:%M UTC')"
echo
cat <<EOT
| figure | sgv | peer, same run |
|---|---|---|
| generation of all 530 settings (median of 7, interleaved) | $(fig sgv_generate_530_ms 3) ms (sgv_generate_530_ms); from cells passed in $(fig sgv_generate_530_in_cell_ms 3) ms (sgv_generate_530_in_cell_ms) | gemmi $(fig gemmi_generate_530_ms 3) ms (gemmi_generate_530_ms); spglib database decode $(fig spglib_decode_530_ms 3) ms (spglib_decode_530_ms) |
| element enumeration, one cell of each of the 230 groups | $(fig Elements230OneCell_ms) ms, $(fig Elements230OneCell_elements 0) elements (Elements230OneCell_ms) | |
| Fd-3m export, all layers, ${anims} animations (process start to file on disk) | best ${fd3m_best} ms, median ${fd3m_median} ms of 11; CPU (user+sys) ${fd3m_cpu} ms, mean of 20; peak $((fd3m_kb / 1024)) MB; $((fd3m_bytes / 1024)) KiB | |
| export of all 230 groups, one process each | ${all_ms} ms total, slowest No. ${slow_g} ${slow_ms} ms | |
| export of all 230 groups, one process for all (scene + GLB in memory) | $(fig AllGroupsGlb_ms 0) ms, slowest No. $(fig AllGroupsGlb_slowest_group 0) $(fig AllGroupsGlb_slowest_ms 1) ms | |
| Fd-3m web profile (Draco, instancing, quantization) | $((web_bytes / 1024)) KiB in ${web_ms} ms | gltf-transform draco of the default file: $((gt_bytes / 1024)) KiB in ${gt_ms} ms |
${super_rows}${page_rows}
${blender_rows}${batch_rows}
EOT
