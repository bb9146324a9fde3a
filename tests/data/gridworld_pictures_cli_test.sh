#!/bin/sh
# ctest satsim_gridworld_pictures_cli: pictures of `satsim run` on a gridworld scenario.
# Same picture bytes for --threads 1 / LP_NUM_THREADS=1 and --threads 2 / LP_NUM_THREADS=4;
# without a usable OpenGL 3.3 context (simulated with MESA_GL_VERSION_OVERRIDE=2.1) the run
# fails with exit 1 and a message naming [output] pictures, writing nothing; with
# output.pictures=false and output.figures=false it then succeeds without pictures.
# Usage: gridworld_pictures_cli_test.sh SATSIM SOURCE_DIR WORK_DIR
satsim=$1 src=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
scenario="$src/scenarios/gridworld/figure1.toml"
small="--set experiment.learners=4 --set experiment.epochs=500 --quiet"

LP_NUM_THREADS=1 "$satsim" run "$scenario" $small --threads 1 --out "$work/a" >/dev/null || fail "run a: exit $?"
LP_NUM_THREADS=4 "$satsim" run "$scenario" $small --threads 2 --out "$work/b" >/dev/null || fail "run b: exit $?"
for f in satisficing_policy.png satisficing_values.png learning_curves.png; do
  [ -s "$work/a/pictures/$f" ] || fail "missing pictures/$f"
  cmp -s "$work/a/pictures/$f" "$work/b/pictures/$f" || fail "pictures/$f differs between thread counts"
done

MESA_GL_VERSION_OVERRIDE=2.1 "$satsim" run "$scenario" $small --out "$work/c" >/dev/null 2>"$work/c.err"
rc=$?
[ "$rc" -eq 1 ] || fail "no GL 3.3: exit $rc, expected 1"
grep -q 'pictures = false and figures = false' "$work/c.err" || fail "no GL 3.3: message was $(cat "$work/c.err")"
[ ! -e "$work/c" ] || fail "no GL 3.3: $work/c was written"

MESA_GL_VERSION_OVERRIDE=2.1 "$satsim" run "$scenario" $small --set output.pictures=false --set output.figures=false \
  --out "$work/d" >/dev/null || fail "pictures off: exit $?"
[ -s "$work/d/curve.csv" ] && [ -s "$work/d/report.md" ] && [ ! -e "$work/d/pictures" ] || fail "pictures off: wrong outputs"
grep -q 'pictures = false' "$work/d/scenario.toml" || fail "pictures off: not in the effective scenario"
echo "gridworld pictures: ok"
