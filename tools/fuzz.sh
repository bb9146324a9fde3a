#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ with clang (ASan + UBSan) in build-fuzz/ and runs
# each for N seconds (default 50), as many at once as there are cores, seeded from the
# corpora kept in fuzz/corpus/<target>/ and from scenarios/, maps, logs and traces of the
# repository. Exits non-zero on the first crash, hang, leak or UB report; the input that
# caused it is left in build-fuzz/artifacts/. Prints the executions each target reached.
#   usage: tools/fuzz.sh [seconds]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-50}"
build="${SATSIM_FUZZ_BUILD:-build-fuzz}"
jobs="${SATSIM_FUZZ_JOBS:-$(nproc)}"  # fuzzers running at once
targets=(scenario_fuzz map_fuzz override_fuzz step_log_fuzz trace_fuzz table_fuzz sweep_fuzz checkpoint_fuzz
  merge_csv_fuzz)

CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSATSIM_FUZZ=ON \
  -DSATSIM_BUILD_TESTS=OFF -DSATSIM_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --target "${targets[@]}" -j"$jobs"

seed() {  # seed <corpus dir> <files...>: copies seeds in under content-free names
  local dir="$1"; shift
  mkdir -p "$dir"
  for f in "$@"; do
    [ -f "$f" ] || continue
    cp "$f" "$dir/seed-$(basename "$(dirname "$f")")-$(basename "$f")"
  done
}
for target in "${targets[@]}"; do seed "$build/corpus/$target" fuzz/corpus/"$target"/*; done
seed "$build/corpus/scenario_fuzz" scenarios/*.toml scenarios/*/*.toml tests/regression/*.toml tests/catalogue/*.toml
seed "$build/corpus/map_fuzz" scenarios/maps/*.txt tests/catalogue/maps/*.txt
seed "$build/corpus/step_log_fuzz" tests/catalogue/logs/*.csv
seed "$build/corpus/sweep_fuzz" scenarios/sweeps/*.toml tests/catalogue/sweeps/*.toml
seed "$build/corpus/table_fuzz" scenarios/following/policies/*.tables
mkdir -p "$build/artifacts"

# TOML inputs get room for a document nested far deeper than the 64 levels allowed (the
# depth bound is what they probe); line-based formats need less.
max_len() {
  case "$1" in
    scenario_fuzz|override_fuzz|sweep_fuzz) echo 131072 ;;
    *) echo 16384 ;;
  esac
}

run_one() {
  local target="$1" log="$build/$1.log"
  # -timeout: one input taking 10 s is a hang; -rss_limit_mb: 2 GB is a runaway allocation.
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/fuzz/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$target")" \
    -dict="fuzz/${target%_fuzz}.dict" -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$build/corpus/$target" >"$log" 2>&1
}

echo "== ${#targets[@]} targets, ${seconds} s each, ${jobs} at a time"
for target in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
  ( status=0; run_one "$target" || status=$?; echo "$status" >"$build/$target.rc" ) &
done
wait
status=0
for target in "${targets[@]}"; do
  log="$build/$target.log"
  if [ "$(cat "$build/$target.rc")" != 0 ]; then
    echo "$target: FAILED, see $log and $build/artifacts/"
    tail -n 40 "$log"
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  corpus=$(ls "$build/corpus/$target" | wc -l)
  echo "$target: $execs executions, corpus $corpus inputs"
done
exit "$status"
