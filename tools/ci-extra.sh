#!/usr/bin/env bash
# CI stages after tools/test.sh (.ci/run calls both):
#   1. a second build with AddressSanitizer + UBSan (SATSIM_SANITIZE) running the unit
#      tests and the bad-input catalogue (the regression runs are left to the Release build);
#   2. the libFuzzer targets (fuzz/), SATSIM_FUZZ_RUNS executions each (default 10^6), as many
#      at a time as there are cores, via tools/fuzz.sh: nine targets on 2 cores took 14.6
#      minutes beside two builds (README.md, "Fuzzing").
# Each stage prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
fuzz_runs="${SATSIM_FUZZ_RUNS:-1000000}"

stage() {
  local name="$1"; shift
  local start=$SECONDS
  "$@"
  echo "ci stage '$name': $((SECONDS - start)) s"
}

sanitized_tests() {
  # No Python package here: an ASan-instrumented extension cannot be loaded into an
  # uninstrumented interpreter (the Release stage tests it), and for the same reason the
  # install test (a consumer linking the instrumented libraries without ASan) is left out.
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSATSIM_SANITIZE=ON -DSATSIM_BUILD_BENCH=OFF \
    -DSATSIM_BUILD_PYTHON=OFF >/dev/null
  cmake --build build-asan -j"$jobs"
  # Mesa (libOSMesa, llvmpipe) keeps a few hundred bytes per context until exit: its leaks,
  # not ours, so LeakSanitizer is told to ignore allocations made inside those libraries.
  printf 'leak:libOSMesa.so\nleak:libLLVM\nleak:libgallium\nleak:libglapi\n' > build-asan/lsan.supp
  # halt_on_error: a UB report fails the test that triggered it.
  LSAN_OPTIONS="suppressions=$PWD/build-asan/lsan.supp:print_suppressions=0" ASAN_OPTIONS=detect_leaks=1 \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j"$jobs" -E '^regression|^install_consumer$'
}

stage "asan+ubsan build and unit tests" sanitized_tests
stage "fuzzers (${fuzz_runs} executions each)" tools/fuzz.sh "$fuzz_runs"
