"""Throughput of the Python binding (a benchmark, not a test): GridWorldEnv.step called from Python,
GridWorldEnv.step_many (the same steps in C++, one call per batch), and SatisficingLearner.act + update
from Python, on the figure-1 world.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--steps N] [--repeats R]

Prints the median of R repeats of each, in steps per second (wall time: run on a quiet machine).
"""

import argparse
import pathlib
import statistics
import time

import numpy as np

import satsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "gridworld" / "figure1.toml"


def env_step(n):
    env = satsim.GridWorldEnv(SCENARIO, max_episode_steps=None)
    actions = np.random.default_rng(0).integers(4, size=n).tolist()
    step, reset = env.step, env.reset
    reset(seed=0)
    t = time.perf_counter()
    for a in actions:
        if step(a)[2]:
            reset()
    return n / (time.perf_counter() - t)


def env_step_many(n, batch=4096):
    env = satsim.GridWorldEnv(SCENARIO, max_episode_steps=None)
    actions = np.random.default_rng(0).integers(4, size=n)
    env.reset(seed=0)
    t = time.perf_counter()
    done = 0
    while done < n:
        obs, _, terminated, _ = env.step_many(actions[done:done + batch])
        done += len(obs)
        if terminated[-1]:
            env.reset()
    return n / (time.perf_counter() - t)


def act_update(n):
    """act + update of a satisficing learner on a fixed synthetic transition list (no env)."""
    agent = satsim.SatisficingLearner(24, 4, seed=1)
    rng = np.random.default_rng(1)
    nexts = rng.integers(24, size=n).tolist()
    rewards = rng.choice([0.0, 0.0, 0.0, -1.0, 1.0], size=n).tolist()
    act, update = agent.act, agent.update
    agent.begin_epoch(0)
    s = 0
    t = time.perf_counter()
    for i in range(n):
        a = act(s)
        s2 = nexts[i]
        update(s, a, rewards[i], s2, False)
        s = s2
    return n / (time.perf_counter() - t)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=1_000_000)
    p.add_argument("--repeats", type=int, default=3)
    args = p.parse_args()
    for name, f in (("GridWorldEnv.step (Python loop)", env_step),
                    ("GridWorldEnv.step_many (batches of 4096)", env_step_many),
                    ("SatisficingLearner.act + update (Python loop)", act_update)):
        rates = [f(args.steps) for _ in range(args.repeats)]
        print(f"{name:48s} {statistics.median(rates) / 1e6:6.2f} M steps/s  (runs: "
              + ", ".join(f"{r / 1e6:.2f}" for r in rates) + ")")


if __name__ == "__main__":
    main()
