#!/usr/bin/env python3
"""Runs tools/bench_status.py on a bench folder whose state is known by construction: the
Section 4.4 bench (6 runs: satisficing and normalized_softmax at rc 0.6, 0.9, 0.99) with only
shard 0 of 6 run (run 0 finished), a checkpoint folder made for run 1, the rest not started.
Then a broken summary.json must give exit 2 and one line naming it.
Usage: bench_status_test.py SATSIM OUT_DIR"""
import json
import os
import shutil
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
tool = os.path.join(os.path.dirname(os.path.dirname(here)), "tools", "bench_status.py")
satsim, out = sys.argv[1], sys.argv[2]
bench = os.path.join(out, "bench")
shutil.rmtree(bench, ignore_errors=True)
subprocess.run([satsim, "bench", "paper", "--learners", "1", "--epochs", "100", "--sections", "4.4", "--out", bench,
                "--shard", "0/6", "--quiet"], check=True, stdout=subprocess.DEVNULL)
runs = os.path.join(bench, "sweep-4.2", "runs")
(finished,) = os.listdir(runs)
with open(os.path.join(bench, "sweep-4.2", "sweep_plan.toml")) as f:
    ids = [line.split('"')[1] for line in f if line.startswith("id = ")]
os.makedirs(os.path.join(runs, ids[1], "checkpoint"))
with open(os.path.join(runs, finished, "summary.json")) as f:
    a = json.load(f)["algorithms"][0]

text = subprocess.run([sys.executable, tool, bench], check=True, capture_output=True, text=True).stdout
lines = text.splitlines()
expected = [
    "| 0 | 4.2/4.4 | world.rc 0.6 | satisficing | finished | %.4g ± %.4g | %.4g ± %.4g | %d / %d | %.3g | %.0f |" % (
        a["steady_path_length"], a["steady_path_length_ci95"], a["steady_collisions"], a["steady_collisions_ci95"],
        a["capped_learning_epochs"], a["capped_test_trials"], a["env_steps"], a["wall_seconds"]),
    "| 1 | 4.2/4.4 | world.rc 0.6 | normalized_softmax | checkpoint |  |  |  |  |  |",
    "| 2 | 4.2/4.4 | world.rc 0.9 | satisficing | not started |  |  |  |  |  |",
    "| 5 | 4.2/4.4 | world.rc 0.99 | normalized_softmax | not started |  |  |  |  |  |",
    "1 of 6 runs finished: %.3g environment steps, %.0f s of run wall time." % (a["env_steps"], a["wall_seconds"]),
]
failures = [e for e in expected if e not in lines]
if ids[0] != finished:
    failures.append("shard 0 ran " + finished + ", not the plan's first run " + ids[0])
if len([l for l in lines if l.split(" ")[1:2] and l.split(" ")[1].isdigit()]) != 6:
    failures.append("not one row a run")

with open(os.path.join(runs, finished, "summary.json"), "w") as f:
    f.write("{ not json")
bad = subprocess.run([sys.executable, tool, bench], capture_output=True, text=True)
if bad.returncode != 2 or bad.stdout or len(bad.stderr.splitlines()) != 1 or "summary.json" not in bad.stderr:
    failures.append("broken summary.json: exit %d, stderr %r" % (bad.returncode, bad.stderr))
empty = subprocess.run([sys.executable, tool, out], capture_output=True, text=True)
if empty.returncode != 2 or "not a bench paper output folder" not in empty.stderr:
    failures.append("a folder without a bench: exit %d, stderr %r" % (empty.returncode, empty.stderr))

if failures:
    print("bench_status_test: " + "; ".join(failures) + "\nin:\n" + text, file=sys.stderr)
    sys.exit(1)
print("ok")
