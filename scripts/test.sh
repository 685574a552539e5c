#!/usr/bin/env bash
# Quick start, step 2: run the whole test suite (installs and builds first if needed).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
cd build
ctest --output-on-failure -j"$(nproc)" "$@"
