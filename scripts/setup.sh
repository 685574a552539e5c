#!/usr/bin/env bash
# Quick start, step 1: install what is missing, build, and export the seed's diamond (Fd-3m) as a glTF scene.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/sgv export 227 -o out/diamond.glb
echo "setup: wrote $(pwd)/out/diamond.glb (Fd-3m, the seed's diamond) - open it in Blender or a glTF viewer"
