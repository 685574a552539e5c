#!/usr/bin/env bash
# Quick start, step 2: run the whole test suite. Installs and builds what is missing first:
#   build/       the Release build (the unit tests, the CLI tests and the tests driving real tools)
#   build-asan/  the unit tests built with AddressSanitizer + UndefinedBehaviorSanitizer
#   build-fuzz/  the libFuzzer harnesses (clang)
# then runs everything as one CTest run in build/ (extra arguments go to ctest, e.g. -L symmetry).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSGV_SANITIZE=ON -DSGV_BUILD_BENCH=OFF >/dev/null
cmake --build build-asan -j"$(nproc)"
bash scripts/fuzz.sh --build-only
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
