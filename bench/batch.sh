#!/usr/bin/env bash
# Throughput of `sgv batch` (files/s) on COPIES copies of the COD CIFs in tests/data/cifs/, side by side with
# one `sgv export` process per file on the same files and with gemmi's own read of them (build/sgv-gemmi-read:
# parse + small structure + unit-cell sites, one process), in one run on this machine:
#   bash bench/batch.sh              a markdown table (the machine and the load first)
#   bash bench/batch.sh --rows       the table's rows only (bench/compare.sh puts them in its table)
#   COPIES=50 JOBS="1 2 4" bash bench/batch.sh
# Needs build/sgv and build/sgv-gemmi-read (cmake --build build --target sgv sgv-gemmi-read; bench enabled).
# Every run writes .glb files with the default layers; the timings are wall-clock on a shared machine.
set -euo pipefail
cd "$(dirname "$0")/.."
SGV=./build/sgv
GEMMI=./build/sgv-gemmi-read
COPIES=${COPIES:-200}
JOBS=${JOBS:-"1 2"}
rows_only=false
[ "${1:-}" = "--rows" ] && rows_only=true
for f in "$SGV" "$GEMMI"; do
  [ -x "$f" ] || { echo "batch.sh: missing $f (cmake --build build --target sgv sgv-gemmi-read)" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
load() { cut -d' ' -f1-3 /proc/loadavg; }
load_start=$(load)
# measure CMD...: sets real_ms and cpu_ms (user + sys of the command and the children it waited for)
measure() {
  /usr/bin/time -f "%e %U %S" -o "$tmp/time.txt" "$@"
  read -r real user sys < "$tmp/time.txt"
  real_ms=$(echo "$real * 1000 / 1" | bc); cpu_ms=$(echo "($user + $sys) * 1000 / 1" | bc)
  [ "$real_ms" -lt 1 ] && real_ms=1
  [ "$cpu_ms" -lt 1 ] && cpu_ms=1
  return 0
}
rate() { echo "scale=1; $1 * 1000 / $2" | bc; }

for k in $(seq "$COPIES"); do
  mkdir -p "$tmp/in/c$k"
  cp tests/data/cifs/*.cif "$tmp/in/c$k/"
done
find "$tmp/in" -name '*.cif' | sort > "$tmp/list.txt"
n=$(wc -l < "$tmp/list.txt")

echo "batch.sh: $n files; gemmi read ..." >&2
measure "$GEMMI" "@$tmp/list.txt" > "$tmp/gemmi.txt"; gemmi_ms=$real_ms; gemmi_cpu=$cpu_ms

declare -A batch_ms batch_cpu
for j in $JOBS; do
  echo "batch.sh: sgv batch -j$j ..." >&2
  rm -rf "$tmp/out-j$j"
  measure "$SGV" batch "@$tmp/list.txt" -o "$tmp/out-j$j" -j "$j" > "$tmp/summary-j$j.txt" 2>/dev/null
  batch_ms[$j]=$real_ms; batch_cpu[$j]=$cpu_ms
done

echo "batch.sh: one sgv export process per file ..." >&2
mkdir -p "$tmp/out-each"
cat > "$tmp/each.sh" <<EOS
k=0
while read -r f; do
  k=\$((k + 1))
  "$SGV" export --cif "\$f" -o "$tmp/out-each/\$k.glb" 2>/dev/null
done < "$tmp/list.txt"
EOS
measure bash "$tmp/each.sh"; each_ms=$real_ms; each_cpu=$cpu_ms

each_rate=$(rate "$n" "$each_ms")
$rows_only || {
  cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
  echo "Machine: $(nproc) cores, ${cpu}; load average at start ${load_start}, at end $(load); $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo
  echo "| figure | sgv | peer, same run |"
  echo "|---|---|---|"
}
echo "| one \`sgv export\` process per file, ${n} COD CIFs (${COPIES} copies of tests/data/cifs), .glb | ${each_rate} files/s (${each_ms} ms wall, ${each_cpu} ms CPU) | gemmi read (parse + small structure + cell sites, one process): $(rate "$n" "$gemmi_ms") files/s (${gemmi_ms} ms wall, ${gemmi_cpu} ms CPU) |"
for j in $JOBS; do
  r=$(rate "$n" "${batch_ms[$j]}")
  echo "| \`sgv batch -j$j\`, the same files, .glb | ${r} files/s (${batch_ms[$j]} ms wall, ${batch_cpu[$j]} ms CPU): $(echo "scale=1; ${each_ms} / ${batch_ms[$j]}" | bc)x one process per file in wall time, $(echo "scale=1; ${each_cpu} / ${batch_cpu[$j]}" | bc)x in CPU time | |"
done
