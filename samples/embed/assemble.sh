#!/usr/bin/env bash
# Puts the <model-viewer> example into DEST with everything it needs locally: index.html, model-viewer from npm
# (three.js included) and three's Draco decoder. Then copy .glb files into DEST and serve it
# (cd DEST && python3 -m http.server): docs/embedding.md. Usage: bash samples/embed/assemble.sh DEST
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
dest="${1:?usage: assemble.sh DEST}"
mv_js="$root/node_modules/@google/model-viewer/dist/model-viewer-umd.min.js"
draco="$root/node_modules/three/examples/jsm/libs/draco/gltf"
for f in "$mv_js" "$draco/draco_wasm_wrapper.js" "$draco/draco_decoder.wasm"; do
  [ -f "$f" ] || { echo "assemble.sh: $f is missing: run bash scripts/install-deps.sh" >&2; exit 1; }
done
mkdir -p "$dest/vendor/draco"
cp "$root/samples/embed/index.html" "$dest/index.html"
cp "$mv_js" "$dest/vendor/"
cp "$draco/draco_wasm_wrapper.js" "$draco/draco_decoder.wasm" "$dest/vendor/draco/"
