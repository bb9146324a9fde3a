#!/bin/sh
# ctest satsim_sweep_following_cli: `satsim sweep` on car-following sweeps with a bad axis
# key and a bad axis value: the one-line located error, exit 2, nothing written.
# Usage: sweep_following_cli_test.sh SATSIM SOURCE_DIR WORK_DIR
satsim=$1 src=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"

cat >"$work/bad_key.toml" <<TOML
base = "$src/scenarios/following/section5.toml"
seeds = 2
[axes]
"pedal.haptic_force_N" = [[0, 10, 25], [0, 5, 10]]
TOML
"$satsim" sweep "$work/bad_key.toml" --out "$work/out" 2>"$work/bad_key.err"
rc=$?
[ "$rc" -eq 2 ] || fail "bad key: exit $rc, expected 2"
[ ! -e "$work/out" ] || fail "bad key: $work/out was written"
expected="$work/bad_key.toml:4:27: pedal.haptic_force_N: unknown key (did you mean 'haptic_forces_N'?) (run r0000-"
grep -q "^$expected" "$work/bad_key.err" || fail "bad key: message was $(cat "$work/bad_key.err")"
[ "$(wc -l <"$work/bad_key.err")" -eq 1 ] || fail "bad key: message is not one line"

cat >"$work/bad_value.toml" <<TOML
base = "$src/scenarios/following/section5.toml"
[axes]
"learner.gamma" = [0.95, 2]
TOML
"$satsim" sweep "$work/bad_value.toml" --out "$work/out" 2>"$work/bad_value.err"
rc=$?
[ "$rc" -eq 2 ] || fail "bad value: exit $rc, expected 2"
[ ! -e "$work/out" ] || fail "bad value: $work/out was written"
grep -q "^$work/bad_value.toml:3:26: learner.gamma: .*(run r0001-" "$work/bad_value.err" \
  || fail "bad value: message was $(cat "$work/bad_value.err")"
echo "satsim sweep (car-following errors): ok"
