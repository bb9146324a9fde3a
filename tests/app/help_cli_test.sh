#!/bin/sh
# ctest satsim_help_cli: the command line helps (issue: defaults, examples, "did you mean",
# validate on sweep files, the merge hint of shards, completion, the manual page).
# Usage: help_cli_test.sh SATSIM SOURCE_DIR WORK_DIR
satsim=$1 src=$2 work=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"

# Every flag's default and an example in each subcommand's help.
"$satsim" run --help >"$work/run.help" || fail "run --help"
grep -q -- "--threads.*=0" "$work/run.help" || fail "run --help shows no default of --threads: $(cat "$work/run.help")"
grep -q -- "--progress.*=auto" "$work/run.help" || fail "run --help shows no default of --progress"
"$satsim" sweep --help | grep -q -- "--time.*=04:00:00" || fail "sweep --help shows no default of --time"
for sub in run validate check render sweep merge completion man "bench paper"; do
  # shellcheck disable=SC2086
  "$satsim" $sub --help | grep -q "^Example: satsim $sub" || fail "$sub --help has no example"
done

# An unknown subcommand: one line with the nearest name, exit 2.
"$satsim" rum x.toml 2>"$work/rum.err"; rc=$?
[ "$rc" -eq 2 ] || fail "rum: exit $rc"
[ "$(cat "$work/rum.err")" = "satsim: unknown subcommand 'rum' (did you mean 'run'?) (see satsim --help)" ] ||
  fail "rum: $(cat "$work/rum.err")"
"$satsim" bench papr 2>"$work/papr.err"; rc=$?
[ "$rc" -eq 2 ] || fail "papr: exit $rc"
[ "$(cat "$work/papr.err")" = "satsim bench: unknown subcommand 'papr' (did you mean 'paper'?) (see satsim bench --help)" ] ||
  fail "papr: $(cat "$work/papr.err")"

# An unknown key: the nearest known key of its table.
printf 'mode = "gridworld"\n[world]\nmap = "%s"\n[lerner]\ngamma = 0.9\n' "$src/scenarios/maps/figure1.txt" \
  >"$work/typo.toml"
"$satsim" validate "$work/typo.toml" 2>"$work/typo.err"; rc=$?
[ "$rc" -eq 2 ] || fail "typo: exit $rc"
[ "$(cat "$work/typo.err")" = "$work/typo.toml:4:1: lerner: unknown key (did you mean 'learner'?)" ] ||
  fail "typo: $(cat "$work/typo.err")"

# The reason a file cannot be read.
"$satsim" validate "$work/missing.toml" 2>"$work/missing.err"
[ "$(cat "$work/missing.err")" = "$work/missing.toml: cannot read file: No such file or directory" ] ||
  fail "missing: $(cat "$work/missing.err")"

# validate takes sweep files (16 runs: scenarios/sweeps/tiny.toml's header) and scenarios alike.
out=$("$satsim" validate "$src/scenarios/sweeps/tiny.toml" "$src/scenarios/default.toml") || fail "validate: $out"
[ "$out" = "$src/scenarios/sweeps/tiny.toml: ok (a sweep of 16 runs)
$src/scenarios/default.toml: ok" ] || fail "validate: $out"

# A shard in its own folder: the hint names every shard's folder, and that command works.
for i in 0 1; do
  "$satsim" sweep "$src/scenarios/sweeps/tiny.toml" --out "$work/tiny_$i" --shard "$i/2" --threads 1 --quiet \
    >"$work/shard$i.out" || fail "shard $i"
done
hint=$(sed -n 's/^when every shard is done: //p' "$work/shard1.out")
[ "$hint" = "satsim merge $work/tiny_0 $work/tiny_1" ] || fail "hint: $(cat "$work/shard1.out")"
# shellcheck disable=SC2086
"$satsim" ${hint#satsim } >/dev/null || fail "the hinted merge failed"
[ -f "$work/tiny_0/report.md" ] || fail "the hinted merge wrote no report"

# A sweep's default folder is its path below scenarios/, as a run's is: two sweeps of the
# same stem in different folders cannot mix (the emitted script names it, made absolute).
(cd "$work" && "$satsim" sweep "$src/scenarios/sweeps/tiny.toml" --emit parallel >"$work/emit.sh") || fail "emit"
grep -q -- "--out $work/out/sweeps/tiny " "$work/emit.sh" || fail "default sweep folder: $(grep -m1 -- --out "$work/emit.sh")"

# Completion and the manual page come from the same definition; docs/satsim.1 is current.
"$satsim" completion bash >"$work/satsim.bash" || fail "completion"
bash -n "$work/satsim.bash" || fail "the completion script is not bash"
grep -q -- '"run") words=".*--force' "$work/satsim.bash" || fail "completion lacks run --force"
"$satsim" man >"$work/satsim.1" || fail "man"
cmp -s "$work/satsim.1" "$src/docs/satsim.1" ||
  fail "docs/satsim.1 is not what 'satsim man' prints: run build/app/satsim man > docs/satsim.1"
echo "ok"
