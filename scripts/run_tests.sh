#!/usr/bin/env bash
# The default test set: every module, fast variants (labels unit, validation, cli).
# Heavy validation and benchmarks are separate:  ctest --test-dir build -L heavy | -L bench
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --test-dir build -LE "heavy|bench" -j "${PSCREEP_JOBS:-$(nproc)}" --output-on-failure "$@"
