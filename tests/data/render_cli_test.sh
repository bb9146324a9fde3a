#!/bin/sh
# ctest satsim_render_cli: `satsim render` on the logs of make_step_logs.py.
# Usage: render_cli_test.sh SATSIM DATA_DIR WORK_DIR
satsim=$1 data=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"

"$satsim" render "$data/step_log_small.csv" --out "$work/one" --every 4 --camera side --width 320 --height 180 \
  || fail "exit $? on a good log"
for f in snap_t0000.000s.png snap_t0003.000s_action.png snap_t0010.000s_collision.png filmstrip_seg000.png; do
  [ -s "$work/one/$f" ] || fail "missing $f"
done

# Two logs: one sub-folder each, named by the log's file stem.
cp "$data/step_log_small.csv" "$work/other.csv"
"$satsim" render "$data/step_log_small.csv" "$work/other.csv" --out "$work/two" --camera top || fail "exit $? on two logs"
[ -s "$work/two/step_log_small/filmstrip_seg000.png" ] && [ -s "$work/two/other/filmstrip_seg000.png" ] \
  || fail "two logs: sub-folders missing"

# A bad log, alone or after a good one: the one-line error, exit 2, nothing written.
"$satsim" render "$data/step_log_small.csv" "$data/step_log_bad.csv" --out "$work/bad" 2>"$work/bad.err"
rc=$?
[ "$rc" -eq 2 ] || fail "bad log: exit $rc, expected 2"
[ ! -e "$work/bad" ] || fail "bad log: $work/bad was written"
grep -q 'step_log_bad.csv:5:22: gap_m: not a number' "$work/bad.err" || fail "bad log: message was $(cat "$work/bad.err")"
[ "$(wc -l <"$work/bad.err")" -eq 1 ] || fail "bad log: message is not one line"

"$satsim" render "$data/step_log_small.csv" --out "$work/x" --camera fisheye 2>/dev/null
[ $? -eq 2 ] || fail "unknown camera: expected exit 2"
echo "satsim render: ok"
