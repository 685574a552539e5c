#!/usr/bin/env bash
# Builds the libFuzzer harnesses with clang into build-fuzz/ and runs each for a bounded time.
#   bash scripts/fuzz.sh                 # build, then run every harness for FUZZ_SECONDS (default 60)
#   bash scripts/fuzz.sh --build-only    # build only (scripts/test.sh does this; CTest runs them)
#   FUZZ_SECONDS=3600 bash scripts/fuzz.sh fuzz_cif   # a long run of one harness
# A crash leaves crash-* files in build-fuzz/artifacts/: turn each into a regression test.
set -euo pipefail
cd "$(dirname "$0")/.."
CXX=clang++ CC=clang cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSGV_FUZZ=ON \
  -DSGV_BUILD_TESTS=OFF -DSGV_BUILD_BENCH=OFF >/dev/null
targets=$(cd tests/fuzz && ls fuzz_*.cpp | sed 's/\.cpp$//')
cmake --build build-fuzz -j"$(nproc)" --target $targets
[ "${1:-}" = "--build-only" ] && exit 0
only="${1:-}"
mkdir -p build-fuzz/artifacts
for t in $targets; do
  [ -n "$only" ] && [ "$only" != "$t" ] && continue
  name=${t#fuzz_}
  mkdir -p build-fuzz/corpus/$name
  cp -n tests/fuzz/$name/corpus/* build-fuzz/corpus/$name/ 2>/dev/null || true
  echo "fuzz: $t for ${FUZZ_SECONDS:-60} s"
  ./build-fuzz/$t -max_total_time="${FUZZ_SECONDS:-60}" -max_len=100000 -close_fd_mask=3 -artifact_prefix=build-fuzz/artifacts/ \
    build-fuzz/corpus/$name
done
