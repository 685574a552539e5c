#!/usr/bin/env bash
# A new user's build: a copy of the sources (no node_modules, no build trees, nothing beside them), configured and
# built with plain `cmake -S . -B build && cmake --build build` on a PATH that has no node, npm or npx; the sgv
# it builds writes .glb .gltf .usda .usdz and .html.
#   bash tests/tools/plain_build.sh SOURCE_DIR WORK_DIR
set -euo pipefail
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work/src" "$work/bin" "$work/out"
tar -C "$src" --exclude=./node_modules --exclude='./build*' --exclude=./.git --exclude=./out -cf - . |
  tar -C "$work/src" -xf -
# Every program of the current PATH but node and npm's.
IFS=: read -r -a dirs <<<"$PATH"
for d in "${dirs[@]}"; do
  [ -d "$d" ] || continue
  for f in "$d"/*; do
    name=$(basename "$f")
    case "$name" in node | nodejs | npm | npx | corepack) continue ;; esac
    [ -x "$f" ] && [ ! -e "$work/bin/$name" ] && ln -s "$f" "$work/bin/$name"
  done
done
export PATH="$work/bin"
if command -v node >/dev/null 2>&1; then echo "plain_build: node is still on PATH" >&2; exit 1; fi
cd "$work/src"
# The plain build as the README's users type it, but only the sgv target (the tests and benchmarks are CTest's own
# build, and the tests look for node to drive the tools).
cmake -S . -B build -DSGV_BUILD_TESTS=OFF -DSGV_BUILD_BENCH=OFF >"$work/configure.log" 2>&1 ||
  { tail -20 "$work/configure.log" >&2; exit 1; }
# find_program also searches /usr/bin whatever PATH says: no cache entry may name node or npm.
if grep -E '=.*/(node|nodejs|npm|npx|esbuild)$' build/CMakeCache.txt >&2; then
  echo "plain_build: the configuration looks for node" >&2
  exit 1
fi
cmake --build build -j2 --target sgv >"$work/build.log" 2>&1 || { tail -30 "$work/build.log" >&2; exit 1; }
for ext in glb gltf usda usdz html; do
  ./build/sgv export 62 -o "$work/out/pnma.$ext"
  [ -s "$work/out/pnma.$ext" ] || { echo "plain_build: no $ext written" >&2; exit 1; }
done
grep -q 'THREE.WebGLRenderer' "$work/out/pnma.html" || { echo "plain_build: page without the viewer" >&2; exit 1; }
echo "plain_build: sgv built without node wrote $(ls "$work/out" | tr '\n' ' ')"
