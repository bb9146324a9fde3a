#!/usr/bin/env python3
"""Runs tools/collision_sources.py on the three-cell world "S.G" at rc 0.7, where every cell is
beside the border and the figures are known by hand.

1. Tables made by hand: a Q-learner whose largest Q points west (a bump) at S and east at the
   middle cell M. At S a step bumps by choice with probability 0.7, by a slip north or south with
   0.2, and moves east with 0.1, so a visit to S lasts 10 steps; at M east reaches the goal with
   0.7, a slip north or south bumps with 0.2 and a slip west returns to S with 0.1, so a visit to M
   lasts 1.25 steps and returns with probability 0.1 / 0.8. S is visited 1 / (1 - 0.125) = 8/7
   times: a trial takes 80/7 steps at S and 10/7 at M, 90/7 = 12.857 in all. Every collision at S
   is on a step whose chosen move bumps (counted chosen): 0.9 * 80/7 = 10.286 a trial; those at M
   are slipped: 0.2 * 10/7 = 0.286; expected in all 74/7 = 10.571.
2. The same world's reference policies point east in both cells: C_S = 0.3 + 0.3 C_S + 0.7 C_M and
   C_M = 0.2 + 0.2 C_M + 0.1 C_S give 0.776 collisions a trial, all slipped, in 3.061 steps.

The trials are seeded, so the tolerances (about three standard errors of 1200 trials) only say how
far a correct count may lie from its expectation. Usage: collision_sources_test.py SATSIM OUT_DIR"""
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
satsim_bin, out = sys.argv[1], sys.argv[2]
package = os.path.join(os.path.dirname(satsim_bin), "..", "python")
sys.path.insert(0, package)
import numpy as np  # noqa: E402

import satsim  # noqa: E402

os.makedirs(out, exist_ok=True)
scenario = os.path.join(out, "three_cells.toml")
with open(scenario, "w") as f:
    f.write('mode = "gridworld"\nseed = 5\n[world]\nmap_text = "S.G\\n"\nrc = 0.7\n'
            '[learner]\nalgorithms = ["softmax"]\ngamma = 0.9\n')
tables = os.path.join(out, "tables")
os.makedirs(tables, exist_ok=True)
for name in os.listdir(tables):
    os.remove(os.path.join(tables, name))
q = np.zeros((3, 4))
q[0] = [0.0, 0.0, 0.0, 1.0]  # S: west, into the border
q[1] = [0.0, 0.0, 1.0, 0.0]  # M: east, to the goal
for i in range(3):
    learner = satsim.QLearner(3, gamma=0.9, seed=i)
    learner.set_tables(q)
    learner.save(os.path.join(tables, f"softmax_w0_l{i}.tables"), epochs_trained=1)

env = dict(os.environ, PYTHONPATH=package)
text = subprocess.run([sys.executable, os.path.join(root, "tools", "collision_sources.py"), scenario, tables, "400"],
                      check=True, capture_output=True, text=True, env=env).stdout
pattern = (r"path ([0-9.]+) ± [0-9.]+; collisions ([0-9.]+) ± [0-9.]+ a trial .*chosen ([0-9.]+) ± [0-9.]+, "
           r"slipped ([0-9.]+) ± [0-9.]+; expected ([0-9.]+) a trial .*; ([0-9.]+) % of steps beside a wall")
failures = []


def check(label, expect):
    line = next((x for x in text.splitlines() if x.strip().startswith(label)), None)
    m = re.search(pattern, line or "")
    if not m:
        failures.append(f"no line for {label!r}")
        return
    got = dict(zip(("path", "collisions", "chosen", "slipped", "expected", "beside"), map(float, m.groups())))
    for key, (value, tolerance) in expect.items():
        if abs(got[key] - value) > tolerance:
            failures.append(f"{label} {key} {got[key]}, expected {value} ± {tolerance}")


if "rc 0.7; 1 world(s); 400 test trials a learner, each with its own seed" not in text:
    failures.append("first line")
check("softmax, 3 learners, its own test rule (1200 trials, 0 stopped",
      {"path": (90 / 7, 1.0), "collisions": (74 / 7, 1.0), "chosen": (72 / 7, 1.0), "slipped": (2 / 7, 0.1),
       "expected": (74 / 7, 1.0), "beside": (100.0, 0.0)})
for policy in ("optimal policy (value iteration, gamma 0.9)", "fewest-collision policy"):
    check(policy, {"path": (3.061, 0.15), "collisions": (0.776, 0.1), "chosen": (0.0, 0.0),
                   "expected": (0.776, 0.1), "beside": (100.0, 0.0)})
empty = subprocess.run([sys.executable, os.path.join(root, "tools", "collision_sources.py"), scenario, out],
                       capture_output=True, text=True, env=env)
if empty.returncode != 2 or "no satisficing_w*_l*.tables" not in empty.stderr:
    failures.append(f"a folder without tables: exit {empty.returncode}, {empty.stderr.strip()!r}")
if failures:
    print("collision_sources_test: " + "; ".join(failures) + "\nin:\n" + text, file=sys.stderr)
    sys.exit(1)
print("ok")
