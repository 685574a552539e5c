#!/usr/bin/env bash
# Exports space groups with the real command line, for the glTF tool tests (tests/tools/gltf.cmake):
#   export_groups.sh SGV OUTDIR EXT [sgv export options...] -- all | N...
# writes OUTDIR/N.EXT with `SGV export N -o OUTDIR/N.EXT options...`; stops at the first failure (non-zero exit).
set -euo pipefail
sgv=$1 out=$2 ext=$3
shift 3
opts=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do opts+=("$1"); shift; done
[ "${1:-}" = "--" ] && shift
groups=("$@")
[ "${groups[*]}" = "all" ] && groups=($(seq 1 230))
rm -rf "$out"
mkdir -p "$out"
for n in "${groups[@]}"; do
  "$sgv" export "$n" -o "$out/$n.$ext" "${opts[@]}"
done
echo "export_groups: wrote ${#groups[@]} files to $out"
