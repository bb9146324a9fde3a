#!/usr/bin/env python3
"""Runs tools/reference_policies.py on the three-cell world "S.G", where both reference policies
point east and their trials are solved by hand. At rc 0.7 a step east from S bumps with
probability 0.3 (a slip north, south or west) and moves with 0.7; from the middle cell M it
reaches the goal with 0.7, bumps with 0.2 and returns to S with 0.1. So T_S = 1 + 0.3 T_S + 0.7 T_M,
T_M = 1 + 0.2 T_M + 0.1 T_S give a path of 1.875 / 0.6125 = 3.0612 steps, and C_S = 0.3 + 0.3 C_S
+ 0.7 C_M, C_M = 0.2 + 0.2 C_M + 0.1 C_S give 0.475 / 0.6125 = 0.7755 collisions. Without slips
(rc 1) the path is 2 moves with no collision. Bad input exits 2 with one line.
Usage: reference_policies_test.py SATSIM OUT_DIR"""
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
satsim_bin, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
scenario = os.path.join(out, "three_cells.toml")
with open(scenario, "w") as f:
    f.write('mode = "gridworld"\nseed = 5\n[world]\nmap_text = "S.G\\n"\nrc = 0.7\n'
            '[learner]\nalgorithms = ["softmax"]\ngamma = 0.9\n')
env = dict(os.environ, PYTHONPATH=os.path.join(os.path.dirname(satsim_bin), "..", "python"))
tool = [sys.executable, os.path.join(root, "tools", "reference_policies.py")]


def run(*args):
    return subprocess.run(tool + list(args), capture_output=True, text=True, env=env)


failures = []
got = run(scenario, "--rc", "0.7,1")
expected = ("rc 0.7: optimal policy (gamma 0.9): path 3.1, collisions 0.7755; "
            "fewest-collision policy: path 3.1, collisions 0.7755\n"
            "rc 1.0: optimal policy (gamma 0.9): path 2.0, collisions 0.0000; "
            "fewest-collision policy: path 2.0, collisions 0.0000\n")
if got.returncode != 0 or got.stdout != expected:
    failures.append(f"S.G: exit {got.returncode}, {got.stdout!r}{got.stderr!r}")
for args, says in ((["--rc", "0.7"], "give a scenario file or --map FILE"),
                   ([scenario, "--rc", "fast"], "--rc fast: expected numbers"),
                   ([scenario, "world.rc", "--rc", "0.7"], "world.rc: expected KEY=JSON"),
                   ([os.path.join(out, "missing.toml"), "--rc", "0.7"], "missing.toml")):
    bad = run(*args)
    if bad.returncode != 2 or says not in bad.stderr or bad.stderr.count("\n") != 1 or bad.stdout:
        failures.append(f"{args}: exit {bad.returncode}, {bad.stderr.strip()!r}")
if failures:
    print("reference_policies_test: " + "; ".join(failures), file=sys.stderr)
    sys.exit(1)
print("ok")
