#!/usr/bin/env bash
# Configures and builds pscreep (Release) in ./build. Incremental: re-running is cheap.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${PSCREEP_JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
cmake --build build -j "$jobs"
