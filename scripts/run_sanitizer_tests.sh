#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build (./build-sanitize) and a subset of the
# default test set under it. The subset (CI): the unit tests of the shared core (parameter
# reading and its checks, the run directory with its undo journal and content checksums, the
# creep integrator, the rate law, material, Digby, cap geometry). They need only pscreep_common
# and the laws (about 30 files): about 6 CPU-minutes of compilation with the sanitizers at -O1, 3-4
# minutes on CI's 2 cores, within its 30 minutes next to the normal build and test run. The DEM
# library alone would add as much again, so the DEM's tests come with the options:
#   bash scripts/run_sanitizer_tests.sh             the subset
#   bash scripts/run_sanitizer_tests.sh --with-dem  also the chain and the prepared-pack reader
#   bash scripts/run_sanitizer_tests.sh --with-cli  also those and the executable: the fuzz test
#                                                   cli_bad_input and the chain end to end
# Any sanitizer report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${PSCREEP_JOBS:-$(nproc)}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
# -O1 without deal.II's loop unrolling (placed after deal.II's -O2): what the sanitizers'
# documentation recommends, and about 30 % less compilation than the optimised build (at -O1
# libstdc++'s <regex> raises false maybe-uninitialized warnings: silenced here only).
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DPSCREEP_CXX_FLAGS_AFTER_DEALII="-O1 -fno-unroll-loops -fno-unroll-all-loops -Wno-maybe-uninitialized" \
      > build-sanitize-configure.log 2>&1 || { cat build-sanitize-configure.log; exit 1; }
tests="test_parameters test_run_directory test_creep_integrator test_rate_law test_material test_digby
       test_cap_geometry"
targets=$tests
case "${1:-}" in
  --with-dem) tests="$tests test_grain_chain aggregate_pack_io"; targets=$tests ;;
  --with-cli) tests="$tests test_grain_chain aggregate_pack_io test_chain_cli cli_bad_input"; targets="$tests pscreep" ;;
  "") ;;
  *) echo "run_sanitizer_tests: unknown option '$1' (--with-dem, --with-cli)" >&2; exit 2 ;;
esac
cmake --build build-sanitize -j "$jobs" --target $targets
# MPI and deal.II allocate at start-up and never free: leaks are not what this run looks for.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize -j "$jobs" --output-on-failure -R "^($(echo $tests | tr ' ' '|'))\$"
