#!/usr/bin/env python3
"""Where a learned table's test policy goes from the start cell, with slips turned off.

    PYTHONPATH=build/python python3 tools/greedy_loops.py SCENARIO TABLES...

For each table file (`satsim run`'s tables/*.tables, output.tables = "all"), follow the
action the test policy takes (the largest Q, the lowest index on a tie: the runner breaks
ties at random, so a tie is reported) from the scenario's start cell, moving as the
chosen action intends (world.rc = 1), until the goal or a cell seen before. A loop means
that only slips can carry the learner out, so its test trials are long or capped: this is
how docs/results/q-initialisation.md explains the stuck greedy learners.
"""
import sys

import numpy as np

import satsim


def main(scenario, tables):
    env = satsim.GridWorldEnv(scenario, set={"world.rc": 1.0}, max_episode_steps=None)
    width = env.width
    start, _ = env.reset(options={"start": "start"})

    def intended(cell, action):
        env.reset(options={"start": cell})
        cell_after, _, goal, _, _ = env.step(action)
        return cell_after, goal

    for path in tables:
        learner = satsim.load_learner(path)
        q = np.array(learner.Q).reshape(learner.num_states, learner.num_actions)
        cell, seen, route = start, {}, []
        while cell not in seen:
            seen[cell] = len(route)
            route.append(cell)
            best = np.flatnonzero(q[cell] == q[cell].max())
            cell, goal = intended(cell, int(best[0]))
            if goal:
                print(f"{path}: reaches the goal in {len(route)} moves")
                break
        else:
            loop = route[seen[cell]:]
            cells = ", ".join(f"({c % width + 1}, {c // width + 1})" for c in loop)
            top = ", ".join(f"{q[c].max():.4f}" for c in loop)
            ties = sum(int((q[c] == q[c].max()).sum() > 1) for c in loop)
            print(f"{path}: a loop of {len(loop)} cells after {seen[cell]} moves: {cells}; "
                  f"largest Q on it {top}; {ties} of its cells tie")


if __name__ == "__main__":
    if len(sys.argv) < 3:
        print("usage: " + __doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2:])
