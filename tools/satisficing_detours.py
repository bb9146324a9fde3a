#!/usr/bin/env python3
"""Where test trials spend their steps: each step's action set against the shortest route.

    PYTHONPATH=build/python python3 tools/satisficing_detours.py SCENARIO TABLES_DIR [TRIALS]

TABLES_DIR holds a `satsim run`'s tables (output.tables = "all"): satisficing_w0_l*.tables and,
if the run had it, softmax_w0_l*.tables. For each learner, TRIALS test trials (default 40) run
from the start cell with the scenario's slips, as the runner's test trials do. A step's action is
"off the route" when the cell it intends to reach is no nearer the goal (in moves without slips)
than the cell it leaves. The script prints:

- each algorithm's path length under its own test rule (satisficing: uniform over the strongly
  satisficing set, the paper's Section 4 rule; softmax: the largest Q) and its off-route choices;
- for satisficing, how many off-route choices were made from a one-action set (the learned values
  point off the route) and how many from a larger set (the uniform draw picked the off-route
  member), and the cells where they happen;
- the path length the same satisficing tables give under other test rules: the largest
  mu_A - mu_R within the set (the runner's departure `experiment.satisficing_test_rule =
  "largest_margin"`, called through the learner) and uniform over the set's on-route members.

Everything is seeded (the trials' slips and draws), so a run prints the same numbers again.
"""
import collections
import glob
import sys

import numpy as np

import satsim
from collision_sources import transitions

ACTIONS = 4


def moves_to_goal(det):
    """For every open cell, the fewest moves to the goal without slips, and each move's cell."""
    succ = {key: (nxt, goal) for key, (nxt, _, goal) in transitions(det).items()}
    dist = collections.defaultdict(lambda: float("inf"))
    into = collections.defaultdict(list)
    frontier = collections.deque()
    for (cell, a), (nxt, goal) in succ.items():
        into[nxt].append(cell)
        if goal:
            dist[nxt] = 0  # the goal itself, so the move into it counts as on the route
            dist[cell] = 1
            frontier.append(cell)
    while frontier:
        x = frontier.popleft()
        for cell in into[x]:
            if dist[cell] > dist[x] + 1:
                dist[cell] = dist[x] + 1
                frontier.append(cell)
    return succ, dist


def trial(env, seed, choose):
    """Steps of one test trial from the start cell; choose(cell) -> action."""
    cell, _ = env.reset(seed=seed, options={"start": "start"})
    steps = 0
    while True:
        cell, _, terminated, truncated, _ = env.step(choose(cell))
        steps += 1
        if terminated or truncated:
            return steps


def trial_seed(learner, t, trials):
    """Each trial its own slips: learners that share a route must not share their draws, or
    the trials are not independent and the interval below is too narrow."""
    return 1000 * (trials * learner + t) + 17


def interval(x):
    return 1.96 * np.std(x, ddof=1) / np.sqrt(len(x))


def main(scenario, tables_dir, trials):
    det = satsim.GridWorldEnv(scenario, set={"world.rc": 1.0}, max_episode_steps=None)
    succ, dist = moves_to_goal(det)
    env = satsim.GridWorldEnv(scenario, max_episode_steps=100000)
    start, _ = env.reset(options={"start": "start"})
    width = env.width
    print(f"shortest route from the start: {dist[start]} moves; {trials} test trials a learner")

    def off_route(cell, a):
        return dist[succ[(cell, a)][0]] >= dist[cell]

    for algorithm in ("satisficing", "softmax"):
        files = sorted(glob.glob(f"{tables_dir}/{algorithm}_w0_l*.tables"),
                       key=lambda p: int(p.rsplit("_l", 1)[1].split(".")[0]))  # learner order
        if not files:
            continue
        paths, off, from_one, from_many, where = [], [], 0, 0, collections.Counter()
        for li, path in enumerate(files):
            learner = satsim.load_learner(path, seed=7)
            for t in range(trials):
                count = [0]

                def choose(cell):
                    nonlocal from_one, from_many
                    a = int(learner.test_action(cell))
                    if off_route(cell, a):
                        count[0] += 1
                        if algorithm == "satisficing":
                            where[cell] += 1
                            if len(learner.strongly_satisficing(cell)) == 1:
                                from_one += 1
                            else:
                                from_many += 1
                    return a

                paths.append(trial(env, trial_seed(li, t, trials), choose))
                off.append(count[0])
        p, o = np.array(paths), np.array(off)
        print(f"{algorithm} ({len(files)} learners, its own test rule): path {p.mean():.1f} ± {interval(p):.1f} "
              f"(median {np.median(p):.0f}, 90th percentile {np.percentile(p, 90):.0f}); off-route choices "
              f"{o.mean():.1f} a trial, {100 * o.sum() / p.sum():.1f} % of steps")
        if algorithm != "satisficing":
            continue
        print(f"  off-route choices from a one-action set: {from_one}; from a larger set: {from_many}")
        print("  cells with the most (x, y from 1 at the southwest corner; moves to the goal):")
        for cell, k in where.most_common(6):
            print(f"    ({cell % width + 1}, {cell // width + 1}), {dist[cell]} moves: {k}")
        for name, rule in (("the largest mu_A - mu_R within the set", "margin"),
                           ("uniform over the set's on-route members (else the whole set)", "on_route")):
            paths = []
            for li, path in enumerate(files):
                learner = satsim.load_learner(path, seed=7)
                rng = np.random.default_rng(5)

                def choose(cell):
                    if rule == "margin":  # the runner's departure rule itself (learner/test_rule.h)
                        return int(learner.largest_margin_action(cell))
                    members = sorted(learner.strongly_satisficing(cell))
                    members = [a for a in members if not off_route(cell, a)] or members
                    return int(members[rng.integers(len(members))])

                paths += [trial(env, trial_seed(li, t, trials), choose) for t in range(trials)]
            p = np.array(paths)
            print(f"  the same tables, test rule {name}: path {p.mean():.1f} ± {interval(p):.1f} "
                  f"(median {np.median(p):.0f})")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        print("usage: " + __doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) == 4 else 40)
