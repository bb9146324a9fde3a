#!/usr/bin/env python3
"""The corridor-family tables of this folder's README from the results.csv of a sweep of sweep.toml.

    /usr/bin/python3 docs/results/corridor-family-k100/make_table.py docs/results/corridor-family-k100/results.csv

Each cell is the mean across the 100 learners of the steady state (the mean of the last 10
test points) ± the half-width of its 95 % t-interval (the results' *_ci95 columns); a check
mark says the mean is within 25 % of the paper's Section 4.2 value.
"""

import csv
import pathlib
import sys

PAPER_PATH = {(0.9, "satisficing"): 50, (0.9, "softmax"): 40, (0.99, "satisficing"): 35, (0.99, "softmax"): 35}
PAPER_COLLISIONS = {(0.9, "satisficing"): 0.3, (0.9, "softmax"): 0.4, (0.99, "satisficing"): 0.03,
                    (0.99, "softmax"): 0.1}
COLUMNS = [(0.9, "satisficing"), (0.9, "softmax"), (0.99, "satisficing"), (0.99, "softmax")]


def figure(x):
    """Three significant digits, fixed point."""
    if x == 0:
        return "0"
    digits = max(0, 2 - int(f"{abs(x):e}".split("e")[1]))
    return f"{x:.{digits}f}"


def main(results):
    members, cells = [], {}
    with open(results, newline="") as f:
        for row in csv.DictReader(f):
            world = row["world"]
            if world not in members:
                members.append(world)
            cells[(world, float(row["world.rc"]), row["algorithm"])] = row
    lines = ["Members: " + "; ".join(f"M{i + 1} `{w}`" for i, w in enumerate(members)), ""]
    for title, key, paper in (("Path length (steps per test trial)", "steady_path_length", PAPER_PATH),
                              ("Collisions per test trial", "steady_collisions", PAPER_COLLISIONS)):
        lines += [f"{title}:", "", "| member | " + " | ".join(f"{a} rc {rc}" for rc, a in COLUMNS) + " |",
                  "|---" * (len(COLUMNS) + 1) + "|",
                  "| paper | " + " | ".join(str(paper[c]) for c in COLUMNS) + " |"]
        agree = [0] * len(COLUMNS)
        for i, w in enumerate(members):
            row = []
            for j, (rc, a) in enumerate(COLUMNS):
                r = cells[(w, rc, a)]
                mean, half = float(r[key]), float(r[key + "_ci95"])
                ok = abs(mean - paper[(rc, a)]) <= 0.25 * paper[(rc, a)]
                agree[j] += ok
                row.append(f"{figure(mean)} ± {figure(half)}" + (" ✓" if ok else ""))
            lines.append(f"| M{i + 1} | " + " | ".join(row) + " |")
        lines += ["| agree | " + " | ".join(f"{n} of {len(members)}" for n in agree) + " |", ""]
    both = [f"M{i + 1}" for i, w in enumerate(members)
            if all(abs(float(cells[(w, 0.9, a)]["steady_path_length"]) - PAPER_PATH[(0.9, a)])
                   <= 0.25 * PAPER_PATH[(0.9, a)] for a in ("satisficing", "softmax"))]
    lines.append("Members where both satisficing and softmax are within 25 % at rc 0.9: "
                 + (", ".join(both) if both else "none") + ".")
    print("\n".join(lines))


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_table.py RESULTS_CSV")
    main(pathlib.Path(sys.argv[1]))
