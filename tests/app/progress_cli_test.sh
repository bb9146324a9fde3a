#!/bin/sh
# ctest satsim_progress_cli: progress goes to stderr only. The same run with --progress always
# (stderr not a terminal: a log) and --progress never writes the same output bytes, and the log
# gets one 100 % line and no progress on stdout.
# Usage: progress_cli_test.sh SATSIM SOURCE_DIR WORK_DIR
satsim=$1 src=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
small="--set experiment.learners=2 --set experiment.epochs=300 --set output.pictures=false --threads 2"
for mode in always never; do
  # shellcheck disable=SC2086
  "$satsim" run "$src/scenarios/default.toml" --out "$work/$mode" --progress "$mode" $small \
    >"$work/$mode.stdout" 2>"$work/$mode.stderr" || fail "run --progress $mode: $(cat "$work/$mode.stderr")"
done
for f in curve.csv worlds.csv scenario.toml tables/satisficing.tables tables/softmax.tables tables/greedy.tables; do
  cmp -s "$work/always/$f" "$work/never/$f" || fail "$f differs between --progress always and never"
done
[ ! -s "$work/never.stderr" ] || fail "--progress never wrote to stderr: $(cat "$work/never.stderr")"
[ "$(grep -c '6/6 learners  100.0%' "$work/always.stderr")" -eq 1 ] || fail "not one 100 % line: $(cat "$work/always.stderr")"
grep -q "learners" "$work/always.stdout" && fail "progress on stdout: $(cat "$work/always.stdout")"
grep -q "$(printf '\r')" "$work/always.stderr" && fail "a log got terminal carriage returns"
echo "ok"
