#!/usr/bin/env bash
# Rebuilds the HTML page's viewer bundle, exporters/html/bundle/, from exporters/html/viewer/ and the npm packages
# pinned in package.json (esbuild, three). The bundle is committed so that a plain CMake build needs no node; the
# test viewer_bundle_committed rebuilds it and compares byte for byte.
#   bash tools/bundle_viewer.sh              # after changing exporters/html/viewer/*.js or style.css
#   bash tools/bundle_viewer.sh OUTDIR       # elsewhere (the test)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-exporters/html/bundle}"
esbuild=node_modules/esbuild/bin/esbuild
draco=node_modules/three/examples/jsm/libs/draco/gltf
for f in "$esbuild" node_modules/three/package.json "$draco/draco_decoder.wasm"; do
  [ -e "$f" ] || { echo "bundle_viewer: missing $f (run: bash scripts/install-deps.sh)" >&2; exit 1; }
done
mkdir -p "$out"
"$esbuild" exporters/html/viewer/main.js --bundle --minify --format=iife --target=es2020 --log-level=warning \
  --outfile="$out/viewer.js"
"$esbuild" exporters/html/viewer/style.css --minify --log-level=warning --outfile="$out/viewer.css"
cp "$draco/draco_wasm_wrapper.js" "$draco/draco_decoder.wasm" "$out/"
