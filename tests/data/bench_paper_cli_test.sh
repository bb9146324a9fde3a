#!/bin/sh
# ctest satsim_bench_paper_cli: `satsim bench paper` through the sweeps at a tiny scale.
# The report and its CSVs are the same bytes on 1 and 2 threads, when run as 3 shards in
# one folder then `--from`, and as 3 shards in 3 folders then `--from A B C --out D`; a
# folder with a shard missing does not report (exit 2, one line naming the missing runs);
# `--from --sections` reports some of a folder's sections, the same bytes as a bench of
# those alone, while the others' runs are unfinished; --emit slurm writes a job array of
# one task per run that ends with `--from`.
# Usage: bench_paper_cli_test.sh SATSIM WORK_DIR
satsim=$1 work=$2
fail() { echo "FAIL: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" || fail "cannot make $work"
tiny="--learners 2 --epochs 100 --quiet"
files="report.md section4_2_table.csv section4_2_curves.csv section4_3_density.csv section4_3_controls.csv sweep-4.2/results.csv
       sweep-4.2/report.md sweep-4.3/results.csv sweep-4.3/report.md"
same() {  # same FOLDER: its files equal those of $work/one
  for f in $files; do
    [ -s "$work/one/$f" ] || fail "missing $f"
    cmp -s "$work/one/$f" "$1/$f" || fail "$f differs between $work/one and $1"
  done
}

"$satsim" bench paper $tiny --threads 1 --out "$work/one" >/dev/null || fail "1 thread: exit $?"
grep -q '^| path length | satisficing |' "$work/one/report.md" || fail "no Section 4.2 table"
grep -q '^Mean convergence ratio softmax / satisficing' "$work/one/report.md" || fail "no Section 4.3 ratio"
# The controls, solved from a run's scenario.toml: the default world's optimal policy waits at
# rc 0.6 and crosses at 0.9 and 0.99 (the figures of tools/reference_policies.py, numpy).
grep -q '^| path length | control: optimal policy, solved | – | 161742 | – | 34.7 | – | 30.4 |$' "$work/one/report.md" \
  || fail "no optimal-policy control row"
grep -q '^| collisions | control: fewest-collision policy, solved | – | 2.72 | – | 0.316 | – | 0.0271 |$' "$work/one/report.md" \
  || fail "no fewest-collision control row"
grep -q '^| 0.99 | 5 | 30.4 | 0.0156 | 30.4 | 0.0156 |$' "$work/one/report.md" || fail "no Section 4.3 control row"
[ -s "$work/one/section4_3_controls.csv" ] || fail "no section4_3_controls.csv"
grep -q '^## Section 4.4' "$work/one/report.md" || fail "no Section 4.4 table"
# Section 4.4's collisions carry their interval: "| 0.60 | a ± b | c ± d | ..."
sed -n '/^## Section 4.4/,/^## Section 4.3/p' "$work/one/report.md" | grep -Eq '^\| 0\.60 \| [0-9.]+ ± [0-9.]+ \| [0-9.]+ ± [0-9.]+ \|' \
  || fail "Section 4.4's collisions have no interval"
"$satsim" bench paper $tiny --threads 2 --out "$work/two" >/dev/null || fail "2 threads: exit $?"
same "$work/two"

for i in 0 1 2; do
  "$satsim" bench paper $tiny --threads 1 --shard $i/3 --out "$work/shared" >/dev/null || fail "shard $i: exit $?"
  "$satsim" bench paper $tiny --threads 2 --shard $i/3 --out "$work/s$i" >/dev/null || fail "shard $i alone: exit $?"
done
[ ! -e "$work/shared/report.md" ] || fail "a shard wrote the report"
"$satsim" bench paper --from "$work/shared" --quiet >/dev/null || fail "--from: exit $?"
same "$work/shared"
"$satsim" bench paper --from "$work/s0" "$work/s1" "$work/s2" --out "$work/merged" --quiet >/dev/null \
  || fail "--from three folders: exit $?"
same "$work/merged"

"$satsim" bench paper --from "$work/s0" "$work/s1" --quiet >/dev/null 2>"$work/missing.err"
rc=$?
[ "$rc" -eq 2 ] || fail "a missing shard: exit $rc, expected 2"
[ "$(wc -l <"$work/missing.err")" -eq 1 ] && grep -q 'runs are not finished' "$work/missing.err" \
  || fail "a missing shard: message was $(cat "$work/missing.err")"

# Some of a folder's sections: the same bytes as a bench of those sections alone, and they
# report while another section's runs are not finished.
"$satsim" bench paper $tiny --sections 4.3 --threads 2 --out "$work/only43" >/dev/null || fail "--sections 4.3: exit $?"
cp -r "$work/one" "$work/part43"
rm "$(find "$work/part43/sweep-4.2/runs" -name done | head -n 1)"
"$satsim" bench paper --from "$work/part43" --out "$work/part43-all" --quiet >/dev/null 2>&1
[ $? -eq 2 ] || fail "--from with a Section 4.2 run unfinished did not refuse"
"$satsim" bench paper --from "$work/part43" --sections 4.3 --out "$work/from43" --quiet >/dev/null \
  || fail "--from --sections 4.3: exit $?"
for f in report.md section4_3_density.csv sweep-4.3/results.csv sweep-4.3/report.md bench_paper.toml; do
  [ -s "$work/only43/$f" ] || fail "--sections 4.3: missing $f"
  cmp -s "$work/only43/$f" "$work/from43/$f" || fail "--from --sections 4.3: $f differs from a 4.3 bench's"
done
[ ! -e "$work/from43/section4_2_table.csv" ] && [ ! -e "$work/from43/sweep-4.2" ] || fail "--sections 4.3 wrote Section 4.2"
"$satsim" bench paper --from "$work/only43" --sections 4.2 --out "$work/not42" --quiet >/dev/null 2>"$work/not42.err"
rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l <"$work/not42.err")" -eq 1 ] && grep -q -- '--sections: 4.2 is not a section of the bench in' "$work/not42.err" \
  || fail "--from --sections 4.2 of a 4.3 folder: exit $rc, $(cat "$work/not42.err")"
[ ! -e "$work/not42" ] || fail "a refused --from wrote its --out"

"$satsim" bench paper --learners 1000 --emit slurm --out "$work/cluster" >/dev/null || fail "--emit slurm: exit $?"
script="$work/cluster/bench_paper.slurm"
grep -q '^#SBATCH --array=0-39$' "$script" || fail "--emit slurm: not 40 tasks: $(cat "$script")"
grep -q 'bench paper --learners 1000 --epochs 20000 --sections 4.2 4.3 4.4 --quiet --out ' "$script" \
  || fail "--emit slurm: shard command: $(cat "$script")"
grep -q "When all tasks are done: .* bench paper --from " "$script" || fail "--emit slurm: no --from step"
echo "bench paper: ok"
