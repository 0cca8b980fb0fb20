#!/usr/bin/env bash
# Configures and builds pscreep (Release) in ./build. Incremental: re-running is cheap.
#   bash scripts/build.sh            every target (the executable and the tests)
#   bash scripts/build.sh pscreep    only the named targets (the main job needs only pscreep)
# PSCREEP_WARNINGS_AS_ERRORS=ON makes the project's warnings errors (CI: .ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${PSCREEP_JOBS:-$(nproc)}
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPSCREEP_WARNINGS_AS_ERRORS="${PSCREEP_WARNINGS_AS_ERRORS:-OFF}" \
  > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j "$jobs" "${targets[@]}"
