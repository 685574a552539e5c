#!/usr/bin/env bash
# Measures sgv side by side with its peers, in one run on this machine, and prints one markdown table.
#   bash bench/compare.sh [> docs/performance.md-table]
# Needs build/sgv and build/sgv-bench (bash scripts/build.sh) and the npm tools (scripts/install-deps.sh).
# Timings are wall-clock on a shared machine: read them as figures of this run, not as limits.
set -euo pipefail
cd "$(dirname "$0")/.."
SGV=./build/sgv
BENCH=./build/sgv-bench
NACL=${NACL:-../shared/data/cifs/NaCl_halite_COD1000041.cif}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

now_ns() { date +%s%N; }
ms_since() { echo $(( ($(now_ns) - $1) / 1000000 )); }
# peak resident memory (kB) and wall time (s) of a command, via GNU time
measure() {
  /usr/bin/time -f "%e %M" -o "$tmp/time.txt" "$@" >/dev/null
  cat "$tmp/time.txt"
}

echo "Running sgv-bench (generation vs gemmi and spglib) ..." >&2
"$BENCH" --json --benchmark_min_time=1 > "$tmp/bench.json" 2>/dev/null
fig() { node -e "const j=require('$tmp/bench.json'); const v=j['$1']; console.log(v===undefined?'n/a':(+v).toFixed(2))"; }

echo "Exporting Fd-3m with all layers, 11 runs ..." >&2
best=999999
for i in $(seq 11); do
  t0=$(now_ns); "$SGV" export 227 -o "$tmp/fd3m.glb"; t=$(ms_since "$t0")
  [ "$t" -lt "$best" ] && best=$t
done
fd3m_ms=$best
fd3m_bytes=$(stat -c %s "$tmp/fd3m.glb")
anims=$(node -e "const fs=require('fs');const b=fs.readFileSync('$tmp/fd3m.glb');const n=b.readUInt32LE(12);console.log(JSON.parse(b.subarray(20,20+n)).animations.length)")

echo "Exporting all 230 groups ..." >&2
slow_ms=0; slow_g=0
t_all=$(now_ns)
for g in $(seq 230); do
  t0=$(now_ns); "$SGV" export "$g" -o "$tmp/g.glb"; t=$(ms_since "$t0")
  if [ "$t" -gt "$slow_ms" ]; then slow_ms=$t; slow_g=$g; fi
done
all_ms=$(ms_since "$t_all")

echo "Web profile vs gltf-transform draco of the default file ..." >&2
"$SGV" export 227 -o "$tmp/fd3m-web.glb" --profile web
web_bytes=$(stat -c %s "$tmp/fd3m-web.glb")
npx --no-install gltf-transform draco "$tmp/fd3m.glb" "$tmp/fd3m-gt.glb" >/dev/null 2>&1
gt_bytes=$(stat -c %s "$tmp/fd3m-gt.glb")

echo "Supercells of rock salt ..." >&2
super_rows=""
for n in 5 11 23 50; do
  atoms=$((8 * n * n * n))
  read -r secs kb < <(measure "$SGV" export --cif "$NACL" --cells "$n,$n,$n" --layers atoms --profile web -o "$tmp/nacl.glb")
  bytes=$(stat -c %s "$tmp/nacl.glb")
  # the machine's own rate for writing the same number of bytes (fsync'ed)
  t0=$(now_ns); head -c "$bytes" /dev/zero > "$tmp/zero.bin"; sync "$tmp/zero.bin"; wms=$(ms_since "$t0")
  super_rows+="| supercell ${n}x${n}x${n} (${atoms} atoms) | $(echo "$secs*1000/1" | bc) ms, peak $((kb / 1024)) MB, $((bytes / 1024)) KiB | writing the same bytes: ${wms} ms |"$'\n'
done

cat <<EOT
| figure | sgv | peer, same run |
|---|---|---|
| generation of all 530 settings | $(fig sgv_generate_530_ms) ms (sgv_generate_530_ms) | gemmi $(fig gemmi_generate_530_ms) ms (gemmi_generate_530_ms); spglib database decode $(fig spglib_decode_530_ms) ms (spglib_decode_530_ms) |
| Fd-3m export, all layers, ${anims} animations (process start to file) | ${fd3m_ms} ms, $((fd3m_bytes / 1024)) KiB | |
| export of all 230 groups (one process each) | ${all_ms} ms total, slowest No. ${slow_g} ${slow_ms} ms | |
| Fd-3m web profile | $((web_bytes / 1024)) KiB | gltf-transform draco of the default file: $((gt_bytes / 1024)) KiB |
${super_rows}
EOT
