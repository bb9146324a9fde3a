#!/usr/bin/env python3
"""A gridworld's two reference policies, solved exactly: what a converged Q-learner does, and
the fewest collisions a policy that reaches the goal can have.

    PYTHONPATH=build/python python3 tools/reference_policies.py SCENARIO [KEY=JSON ...] --rc RC[,RC...]
    PYTHONPATH=build/python python3 tools/reference_policies.py --map FILE --gamma G --rc RC[,RC...]

KEY=JSON pairs override the scenario's keys as `satsim run --set` does, with JSON values
(world.corridor.corridor_positions=[3,12]); the discount is the scenario's learner.gamma unless
--gamma is given. For each slip level it prints the expected path and collisions a test trial
from the start (the linear system of the policy, not a sample) of
- the optimal policy: value iteration on the exact slips with the world's rewards and the
  discount, greedy (ties to the lowest action): a fully converged Q-learner's test trials;
- the fewest-collision policy: each bump costs 1 and each step 1e-4, undiscounted
  (tools/collision_sources.py says why that is the fewest to within 10^-4 a step).

A world whose optimal policy heads for the goal has a path near the shortest route; one whose
optimum waits where slips cannot bump (the paper's "safe zone") has a path of thousands of
steps or more, reached only by slips.
"""
import argparse
import json
import sys
import tomllib

import numpy as np

import satsim
from collision_sources import evaluate, solve, transitions


class Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, like satsim's own errors
        print(f"reference_policies: {message} (usage: --help)", file=sys.stderr)
        sys.exit(2)


def main(argv):
    parser = Parser(description=__doc__.strip().splitlines()[0])
    parser.add_argument("scenario", nargs="?", help="a gridworld scenario file")
    parser.add_argument("overrides", nargs="*", metavar="KEY=JSON")
    parser.add_argument("--map", help="a map file instead of a scenario (the paper's rewards)")
    parser.add_argument("--gamma", type=float, help="the discount (default: the scenario's learner.gamma)")
    parser.add_argument("--rc", required=True, help="slip levels, comma-separated")
    args = parser.parse_args(argv)
    if (args.scenario is None) == (args.map is None):
        parser.error("give a scenario file or --map FILE")
    overrides = {}
    for pair in args.overrides:
        key, sep, value = pair.partition("=")
        if not sep:
            parser.error(f"{pair}: expected KEY=JSON")
        try:
            overrides[key] = json.loads(value)
        except json.JSONDecodeError as e:
            parser.error(f"{pair}: the value is not JSON ({e.msg})")
    gamma = args.gamma
    if gamma is None:
        if args.scenario is None:
            parser.error("--map needs --gamma")
        with open(args.scenario, "rb") as f:
            gamma = tomllib.load(f).get("learner", {}).get("gamma", 0.95)
    try:
        levels = [float(x) for x in args.rc.split(",")]
    except ValueError:
        parser.error(f"--rc {args.rc}: expected numbers separated by commas")

    def world(rc):
        if args.map:
            with open(args.map) as f:
                return satsim.GridWorldEnv(map_text=f.read(), rc=rc, max_episode_steps=None)
        return satsim.GridWorldEnv(args.scenario, set={**overrides, "world.rc": rc}, max_episode_steps=None)

    moves = transitions(world(1.0))
    for rc in levels:
        env = world(rc)
        rw = env.rewards
        optimal = solve(moves, env.num_states, rc,
                        lambda bump, goal: rw["step"] + rw["collision"] * bump + rw["goal"] * goal, gamma, np.max)
        fewest = solve(moves, env.num_states, rc, lambda bump, goal: bump + 1e-4, 1.0, np.min)
        (op, oc), (fp, fc) = (evaluate(moves, env.start_state, rc, p) for p in (optimal, fewest))
        print(f"rc {rc}: optimal policy (gamma {gamma}): path {op:.1f}, collisions {oc:.4f}; "
              f"fewest-collision policy: path {fp:.1f}, collisions {fc:.4f}")


if __name__ == "__main__":
    try:
        main(sys.argv[1:])
    except (OSError, satsim.InputError) as e:
        print(f"reference_policies: {e}", file=sys.stderr)
        sys.exit(2)
