#!/usr/bin/env python3
"""Runs tools/satisficing_detours.py on a run in a three-cell world without slips, "S.G", where
every number is known by hand: the route from S is 2 moves, and a learned Q-learner's largest Q
points east in both cells (1 at the middle cell, gamma = 0.9 at S; west and the bumps are lower),
so softmax's test trials take exactly 2 steps with no off-route choice. Satisficing's line must be
there, at 2 steps or more. Usage: satisficing_detours_test.py SATSIM OUT_DIR"""
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
satsim, out = sys.argv[1], sys.argv[2]
scenario = os.path.join(out, "three_cells.toml")
os.makedirs(out, exist_ok=True)
with open(scenario, "w") as f:
    f.write('mode = "gridworld"\nseed = 5\n[world]\nmap_text = "S.G\\n"\nrc = 1.0\n'
            '[learner]\nalgorithms = ["satisficing", "softmax"]\ngamma = 0.9\n'
            '[experiment]\nlearners = 3\nepochs = 300\n[output]\ntables = "all"\npictures = false\nfigures = false\n')
run = os.path.join(out, "run")
subprocess.run([satsim, "run", scenario, "--out", run, "--force", "--quiet"], check=True, stdout=subprocess.DEVNULL)
env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(satsim), "..", "python"))
text = subprocess.run([sys.executable, os.path.join(root, "tools", "satisficing_detours.py"), scenario,
                       os.path.join(run, "tables"), "5"], check=True, capture_output=True, text=True, env=env).stdout
failures = []
if "shortest route from the start: 2 moves; 5 test trials a learner" not in text:
    failures.append("route line")
if "softmax (3 learners, its own test rule): path 2.0 ± 0.0 (median 2, 90th percentile 2); off-route choices 0.0 a trial, 0.0 % of steps" not in text:
    failures.append("softmax line")
m = re.search(r"satisficing \(3 learners, its own test rule\): path ([0-9.]+)", text)
if not m or float(m.group(1)) < 2.0:
    failures.append("satisficing line")
if failures:
    print("satisficing_detours_test: " + ", ".join(failures) + " wrong in:\n" + text, file=sys.stderr)
    sys.exit(1)
print("ok")
