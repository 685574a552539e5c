#!/usr/bin/env bash
# The web profile against its peer (tests/tools/gltf.cmake): writes OUT/default/NAME.glb and OUT/web/NAME.glb
# with `sgv export`, and OUT/gltf-transform/NAME.glb = `gltf-transform draco` of the default file, for Fd-3m
# (every layer and animation) and a large CIF structure.
#   web_vs_gltf_transform.sh SGV NODE GLTF_TRANSFORM_CLI OUT CIF
set -euo pipefail
sgv=$1 node=$2 cli=$3 out=$4 cif=$5
rm -rf "$out"
mkdir -p "$out/default" "$out/web" "$out/gltf-transform"
"$sgv" export 227 -o "$out/default/fd3m.glb"
"$sgv" export 227 --profile web -o "$out/web/fd3m.glb"
"$sgv" export --cif "$cif" -o "$out/default/structure.glb"
"$sgv" export --cif "$cif" --profile web -o "$out/web/structure.glb"
for n in fd3m structure; do
  "$node" "$cli" draco "$out/default/$n.glb" "$out/gltf-transform/$n.glb" >/dev/null
  echo "$n: web $(stat -c %s "$out/web/$n.glb") bytes, gltf-transform draco $(stat -c %s "$out/gltf-transform/$n.glb") bytes"
done
