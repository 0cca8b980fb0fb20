#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build (./build-sanitize) and a subset of the
# default test set under it. The subset (CI): the unit tests of the shared core (parameter
# reading and its checks, the run directory with its undo journal and checksums, the rate law,
# material, Digby, cap geometry) and of the chain and the pack file (integrator, chain,
# prepared-pack reader). They need only the libraries pscreep_common and pscreep_dem, which
# keeps the build within CI's 30 minutes on 2 cores next to the normal build and test run.
#   bash scripts/run_sanitizer_tests.sh            the subset
#   bash scripts/run_sanitizer_tests.sh --with-cli  also the executable: the fuzz test
#                                                   cli_bad_input and the chain end to end
# Any sanitizer report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${PSCREEP_JOBS:-$(nproc)}
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      > build-sanitize-configure.log 2>&1 || { cat build-sanitize-configure.log; exit 1; }
tests="test_parameters test_run_directory test_rate_law test_material test_digby test_cap_geometry
       test_creep_integrator test_grain_chain aggregate_pack_io"
targets=$tests
if [ "${1:-}" = "--with-cli" ]; then
  tests="$tests test_chain_cli cli_bad_input"
  targets="$tests pscreep"
fi
cmake --build build-sanitize -j "$jobs" --target $targets
# MPI and deal.II allocate at start-up and never free: leaks are not what this run looks for.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-sanitize -j "$jobs" --output-on-failure -R "^($(echo $tests | tr ' ' '|'))\$"
