#!/usr/bin/env python3
"""Where test trials collide: chosen bumps or slips, beside which walls, against two reference policies.

    PYTHONPATH=build/python python3 tools/collision_sources.py SCENARIO TABLES_DIR [TRIALS]

TABLES_DIR holds a `satsim run`'s tables (output.tables = "all"): satisficing_w*_l*.tables and
softmax_w*_l*.tables, of one world or several (Section 4.3). For each learner, TRIALS test trials
(default 40) run from the start cell with the scenario's slips, as the runner's test trials do,
under the algorithm's own test rule (satisficing: uniform over the strongly satisficing set, the
paper's Section 4 rule; softmax: the largest Q). Each trial draws its own slips (seeded by world,
learner and trial): learners that share a route must not share their draws, or the trials are
not independent. A collision is *chosen* when the action itself, carried out without a slip,
bumps into an obstacle or the border: a collision on such a step is counted as chosen (a slip
into another wall on that step is too, as the trial cannot tell the two apart), a collision on
any other step as slipped. Per algorithm it prints:

- the path, and collisions a trial and per 1000 steps, split into chosen and slipped;
- the steps taken beside an obstacle or the border (on a cell where some direction bumps);
- the expected collisions: for each step, the probability that it bumps (rc if the chosen move
  bumps, plus (1 - rc) / 3 for each of the three other directions that bump), summed over the
  trial. The collisions counted are this expectation's draw, so the two agree unless the count
  is wrong; where no move is chosen into a wall it is the route's slip exposure;
- the cells with the most collisions; for satisficing, how many chosen bumps came from a
  one-action strongly satisficing set and how many from a larger one, and the same figures for
  the same tables under the largest mu_A - mu_R within the set (the runner's departure
  `experiment.satisficing_test_rule = "largest_margin"`).

Two reference policies of each world are replayed on as many trials, with the same seeds:
- the optimal policy: value iteration on the exact slips with the learners' discount and
  rewards, the greedy policy of Q* (ties to the lowest action); what a fully converged
  Q-learner with a greedy test rule does;
- the fewest-collision policy: each bump costs 1 and each step 1e-4, undiscounted, so of the
  policies that reach the goal it bumps least (a policy with one collision fewer a trial would
  need 10^4 more steps a trial to be passed over): no test rule that reaches the goal can
  collide much less on that world.
For each it also solves the exact expected path and collisions from the start.

Everything is seeded, so a run prints the same numbers again.
"""
import collections
import glob
import os
import re
import sys

import numpy as np

import satsim

ACTIONS = 4
TRIAL_CAP = 100000  # steps; a trial stopped here counts as it stands (the runner's cap is 10^6)


def transitions(det):
    """For every open cell and direction, (next cell, bumped, reached the goal) without slips."""
    moves = {}
    for cell in range(det.num_states):
        try:
            det.reset(options={"start": cell})
        except ValueError:
            continue  # a wall or the goal: not a start cell
        for d in range(ACTIONS):
            det.reset(options={"start": cell})
            nxt, _, goal, _, info = det.step(d)
            moves[(cell, d)] = (nxt, info["collided"], goal)
    return moves


def arrays(moves, num_states):
    """The moves as arrays over (cell, direction): next cell, bumped, reached the goal."""
    nxt = np.zeros((num_states, ACTIONS), dtype=int)
    bump = np.zeros((num_states, ACTIONS))
    goal = np.zeros((num_states, ACTIONS))
    for (c, d), (n, b, g) in moves.items():
        nxt[c, d], bump[c, d], goal[c, d] = n, b, g
    return nxt, bump, goal


def slip_matrix(rc):
    """P[a, d]: the probability that action a moves in direction d."""
    return np.full((ACTIONS, ACTIONS), (1 - rc) / 3) + np.eye(ACTIONS) * (rc - (1 - rc) / 3)


def solve(moves, num_states, rc, reward, discount, best):
    """Greedy policy of the Bellman fixed point Q(c, a) = sum_d P[a, d] (reward(c, d) + discount
    V(next) unless the goal), V = best(Q); ties to the lowest action."""
    nxt, bump, goal = arrays(moves, num_states)
    cells = sorted({c for c, _ in moves})
    r = reward(bump, goal)
    p = slip_matrix(rc)
    v = np.zeros(num_states)
    for _ in range(1000000):
        q = (r + discount * (1 - goal) * v[nxt]) @ p.T  # (cell, direction) against P[a, d]
        new = np.zeros(num_states)
        new[cells] = best(q[cells], axis=1)
        if np.max(np.abs(new - v)) < 1e-13:
            break
        v = new
    pick = np.argmax if best is np.max else np.argmin
    return {c: int(pick(q[c])) for c in cells}


def evaluate(moves, start, rc, policy):
    """Exact expected steps and collisions of a trial from `start` under `policy`: the linear
    system T = 1 + P T, C = b + P C over the cells that are not the goal."""
    cells = sorted(policy)
    index = {c: i for i, c in enumerate(cells)}
    p_move = np.zeros((len(cells), len(cells)))
    bumps = np.zeros(len(cells))
    p = slip_matrix(rc)
    for c in cells:
        for d in range(ACTIONS):
            nxt, bumped, goal = moves[(c, d)]
            bumps[index[c]] += p[policy[c], d] * bumped
            if not goal:
                p_move[index[c], index[nxt]] += p[policy[c], d]
    a = np.eye(len(cells)) - p_move
    return np.linalg.solve(a, np.ones(len(cells)))[index[start]], np.linalg.solve(a, bumps)[index[start]]


def trial(env, moves, seed, choose, tally):
    """One test trial from the start cell; choose(cell) -> action; counts go into tally."""
    cell, _ = env.reset(seed=seed, options={"start": "start"})
    slip = (1 - env.rc) / 3
    while True:
        a = choose(cell)
        chosen_bump = moves[(cell, a)][1]
        tally["expected"] += env.rc * chosen_bump + slip * sum(moves[(cell, d)][1] for d in range(ACTIONS) if d != a)
        tally["beside"] += any(moves[(cell, d)][1] for d in range(ACTIONS))
        nxt, _, terminated, truncated, info = env.step(a)
        tally["steps"] += 1
        if info["collided"]:
            tally["chosen" if chosen_bump else "slipped"] += 1
            tally["cells"][cell] += 1
        cell = nxt
        if terminated or truncated:
            tally["capped"] += truncated
            return


def new_tally():
    return {"steps": 0, "chosen": 0, "slipped": 0, "expected": 0.0, "beside": 0, "capped": 0, "cells": collections.Counter()}


def report(name, per_trial, width):
    n = len(per_trial)
    steps = np.array([t["steps"] for t in per_trial])
    chosen = np.array([t["chosen"] for t in per_trial])
    slipped = np.array([t["slipped"] for t in per_trial])
    expected = np.array([t["expected"] for t in per_trial])
    both = chosen + slipped
    beside = sum(t["beside"] for t in per_trial)
    ci = lambda x: 1.96 * np.std(x, ddof=1) / np.sqrt(len(x))
    capped = sum(t["capped"] for t in per_trial)
    print(f"{name} ({n} trials, {capped} stopped at {TRIAL_CAP} steps): path {steps.mean():.1f} ± {ci(steps):.1f}; collisions {both.mean():.4f} ± "
          f"{ci(both):.4f} a trial ({1000 * both.sum() / steps.sum():.3f} per 1000 steps): chosen "
          f"{chosen.mean():.4f} ± {ci(chosen):.4f}, slipped {slipped.mean():.4f} ± {ci(slipped):.4f}; "
          f"expected {expected.mean():.4f} a trial ({1000 * expected.sum() / steps.sum():.3f} per 1000 steps); {100 * beside / steps.sum():.1f} % of steps beside a wall, "
          f"{beside / n:.1f} a trial")
    cells = collections.Counter()
    for t in per_trial:
        cells.update(t["cells"])
    top = ", ".join(f"({c % width + 1}, {c // width + 1}): {k}" for c, k in cells.most_common(5))
    print(f"  cells with the most collisions (x, y from 1 at the southwest corner): {top}")


def learner_files(tables_dir, algorithm):
    """{world: [table files]} of one algorithm, in learner order."""
    worlds = collections.defaultdict(list)
    for path in glob.glob(f"{tables_dir}/{algorithm}_w*_l*.tables"):
        w, l = re.fullmatch(rf"{algorithm}_w(\d+)_l(\d+)\.tables", os.path.basename(path)).groups()
        worlds[int(w)].append((int(l), path))
    return {w: [p for _, p in sorted(files)] for w, files in sorted(worlds.items())}


def main(scenario, tables_dir, trials):
    files = {a: learner_files(tables_dir, a) for a in ("satisficing", "softmax")}
    worlds = sorted(set(files["satisficing"]) | set(files["softmax"]))
    if not worlds:
        print(f"collision_sources: {tables_dir}: no satisficing_w*_l*.tables or softmax_w*_l*.tables "
              "(run with --set output.tables=all)", file=sys.stderr)
        sys.exit(2)
    envs = {w: satsim.GridWorldEnv(scenario, world=w, max_episode_steps=TRIAL_CAP) for w in worlds}
    moves = {w: transitions(satsim.GridWorldEnv(scenario, world=w, set={"world.rc": 1.0}, max_episode_steps=None))
             for w in worlds}
    width = envs[worlds[0]].width
    rc = envs[worlds[0]].rc
    print(f"rc {rc}; {len(worlds)} world(s); {trials} test trials a learner, each with its own seed")

    def replay(algorithm, choose_for):
        """Every learner's trials; choose_for(world, learner index, path) -> choose(cell)."""
        per_trial = []
        for w in worlds:
            for li, path in enumerate(files[algorithm].get(w, [])):
                choose = choose_for(w, li, path)
                for t in range(trials):
                    tally = new_tally()
                    trial(envs[w], moves[w], 1000 * (trials * (1000 * w + li) + t) + 17, choose, tally)
                    per_trial.append(tally)
        return per_trial

    gamma = None
    chosen_from = collections.Counter()
    for algorithm in ("satisficing", "softmax"):
        if not files[algorithm]:
            continue
        count = sum(len(f) for f in files[algorithm].values())

        def own_rule(w, li, path):
            learner = satsim.load_learner(path, seed=7)

            def choose(cell):
                a = int(learner.test_action(cell))
                if algorithm == "satisficing" and moves[w][(cell, a)][1]:
                    chosen_from["one" if len(learner.strongly_satisficing(cell)) == 1 else "many"] += 1
                return a
            return choose

        report(f"{algorithm}, {count} learners, its own test rule", replay(algorithm, own_rule), width)
        if gamma is None:  # the learners' discount, for the optimal policy below
            gamma = satsim.load_learner(files[algorithm][worlds[0]][0], seed=7).params["gamma"]
        if algorithm == "softmax":
            continue
        print(f"  chosen bumps from a one-action set: {chosen_from['one']}; from a larger set: {chosen_from['many']}")

        def margin_rule(w, li, path):
            learner = satsim.load_learner(path, seed=7)
            return lambda cell: int(learner.largest_margin_action(cell))

        report("  the same tables, the largest mu_A - mu_R within the set (the departure)", replay(algorithm, margin_rule), width)
    policies = {}
    for w in worlds:
        env = envs[w]
        rw = env.rewards
        optimal = solve(moves[w], env.num_states, env.rc,
                        lambda bump, goal: rw["step"] + rw["collision"] * bump + rw["goal"] * goal, gamma, np.max)
        # Each bump costs 1 and each step 1e-4, undiscounted: a policy that saved one collision
        # a trial would need 10^4 more steps a trial to be passed over, so this is the fewest
        # collisions a policy that reaches the goal can have, to within that trade.
        fewest = solve(moves[w], env.num_states, env.rc, lambda bump, goal: bump + 1e-4, 1.0, np.min)
        policies[w] = (optimal, fewest)
    # As many trials a world as the learners had, on the softmax learners' seeds.
    seeds_of = "softmax" if files["softmax"] else "satisficing"
    for k, name in ((0, f"optimal policy (value iteration, gamma {gamma})"),
                    (1, "fewest-collision policy (reaches the goal, bumps least)")):
        report(name, replay(seeds_of, lambda w, li, path: (lambda cell: policies[w][k][cell])), width)
        exact = np.mean([evaluate(moves[w], envs[w].start_state, envs[w].rc, policies[w][k]) for w in worlds], axis=0)
        print(f"  exact, solved from the start (mean over worlds): path {exact[0]:.1f}, collisions {exact[1]:.4f} a trial")


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        print("usage: " + __doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) == 4 else 40)
