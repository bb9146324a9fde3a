#!/usr/bin/env bash
# Builds the libFuzzer targets in fuzz/ with clang (ASan + UBSan) in build-fuzz/ and runs
# each for RUNS executions (default 10^6), as many at once as there are cores, seeded from
# the corpora kept in fuzz/corpus/<target>/ and from scenarios/, maps, logs and traces of the
# repository. MAX_SECONDS (default 900) bounds each target's time, so a slow machine cannot
# stall CI; a target that stops at the bound short of RUNS fails the stage (its count is
# printed), since the aim is RUNS executions per target. Exits non-zero on any crash, hang,
# leak or UB report; the input that caused it is left in build-fuzz/artifacts/. Prints the
# executions and seconds each target took. SATSIM_FUZZ_SEED (default 1) seeds every target's
# mutations, so a stage that fails in CI fails the same way here; 0 draws a new seed per run
# (for searching further, not for CI).
#   usage: tools/fuzz.sh [runs] [max_seconds]
set -euo pipefail
cd "$(dirname "$0")/.."
runs="${1:-1000000}"
max_seconds="${2:-900}"
build="${SATSIM_FUZZ_BUILD:-build-fuzz}"
jobs="${SATSIM_FUZZ_JOBS:-$(nproc)}"  # fuzzers running at once
fuzz_seed="${SATSIM_FUZZ_SEED:-1}"
# Slowest first (executions per second measured under ASan), so that the last to start are
# the quick ones and the cores finish together.
targets=(override_fuzz sweep_fuzz scenario_fuzz table_fuzz step_log_fuzz merge_csv_fuzz checkpoint_fuzz map_fuzz
  trace_fuzz)

CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSATSIM_FUZZ=ON \
  -DSATSIM_BUILD_TESTS=OFF -DSATSIM_BUILD_BENCH=OFF -DSATSIM_BUILD_PYTHON=OFF >/dev/null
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
    "$build/fuzz/$target" -runs="$runs" -seed="$fuzz_seed" -max_total_time="$max_seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$(max_len "$target")" \
    -dict="fuzz/${target%_fuzz}.dict" -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" \
    "$build/corpus/$target" >"$log" 2>&1
}

echo "== ${#targets[@]} targets, ${runs} executions each (at most ${max_seconds} s), ${jobs} at a time, seed ${fuzz_seed}"
for target in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 1; done
  ( start=$SECONDS; status=0; run_one "$target" || status=$?; echo "$status" >"$build/$target.rc"
    echo $((SECONDS - start)) >"$build/$target.seconds" ) &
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
  echo "$target: $execs executions in $(cat "$build/$target.seconds") s, corpus $corpus inputs"
  # libFuzzer counts the seed corpus's first pass too, so -runs is reached exactly or not at all.
  if [ "$execs" = "?" ] || [ "$execs" -lt "$runs" ]; then
    echo "$target: stopped at the ${max_seconds} s bound short of ${runs} executions"
    status=1
  fi
done
exit "$status"
