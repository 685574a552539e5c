#!/usr/bin/env bash
# Exports space groups with the real command line, for the glTF tool tests (tests/tools/gltf.cmake):
#   export_groups.sh SGV OUTDIR EXT [sgv export options...] -- all | N...
# writes OUTDIR/N.EXT with `SGV export N -o OUTDIR/N.EXT options...`; stops at the first failure (non-zero exit).
# N may also name a subperiodic group: L80, R24, F7 (--layer-group 80, --rod-group 24, --frieze-group 7).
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
  case "$n" in
    L*) group=(--layer-group "${n:1}") ;;
    R*) group=(--rod-group "${n:1}") ;;
    F*) group=(--frieze-group "${n:1}") ;;
    *) group=("$n") ;;
  esac
  "$sgv" export "${group[@]}" -o "$out/$n.$ext" "${opts[@]}"
done
echo "export_groups: wrote ${#groups[@]} files to $out"
