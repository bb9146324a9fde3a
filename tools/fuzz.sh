#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ with clang (ASan + UBSan) in build-fuzz/ and runs
# each for N seconds (default 60), seeded from scenarios/, scenarios/maps/ and the
# bad-input catalogue. Exits non-zero on the first crash, hang, leak or UB report; the
# input that caused it is left in build-fuzz/artifacts/. Prints the executions reached.
#   usage: tools/fuzz.sh [seconds]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
build="${SATSIM_FUZZ_BUILD:-build-fuzz}"
jobs="$(nproc)"

CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSATSIM_FUZZ=ON \
  -DSATSIM_BUILD_TESTS=OFF -DSATSIM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target scenario_fuzz map_fuzz -j"$jobs"

seed() {  # seed <corpus dir> <files...>: copies seeds in under content-free names
  local dir="$1"; shift
  mkdir -p "$dir"
  local i=0
  for f in "$@"; do
    [ -f "$f" ] || continue
    cp "$f" "$dir/seed-$(basename "$(dirname "$f")")-$(basename "$f")"
    i=$((i + 1))
  done
}
seed "$build/corpus/scenario_fuzz" scenarios/*.toml scenarios/*/*.toml tests/regression/*.toml tests/catalogue/*.toml
seed "$build/corpus/map_fuzz" scenarios/maps/*.txt tests/catalogue/maps/*.txt
mkdir -p "$build/artifacts"

status=0
for target in scenario_fuzz map_fuzz; do
  log="$build/$target.log"
  echo "== $target: ${seconds} s"
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: 2 GB is a runaway allocation.
  if ! UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
       "$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
       -dict="fuzz/${target%_fuzz}.dict" -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" "$build/corpus/$target" >"$log" 2>&1; then
    echo "$target: FAILED, see $log and $build/artifacts/"
    tail -n 40 "$log"
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  corpus=$(ls "$build/corpus/$target" | wc -l)
  echo "$target: $execs executions, corpus $corpus inputs"
done
exit "$status"
