"""Throughput of the Python binding (a benchmark, not a test): GridWorldEnv.step called from Python,
GridWorldEnv.step_many (the same steps in C++, one call per batch), and SatisficingLearner.act + update
from Python, on the figure-1 world; then PedalEnv decisions per second from Python against the C++
runner's on the same training segment (scenarios/following/default.toml, train only).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--steps N] [--repeats R]
        [--pedal-seconds S] [--pedal-only] [--pedal-bench build/bench/pedal_bench]

Prints the median of R repeats of each, in steps (decisions) per second (wall time: run on a quiet
machine). The runner's figure is train_decisions / train_wall_seconds of its summary (satsim.run, the
same code as `satsim run`; its training also writes the training log); the Python figure is the
runner's training loop in Python (TryEveryActionFirst + SatisficingLearner.update on PedalEnv.step),
and PedalEnv.step alone with action 0. The runner's training also records (metrics, the 10 Hz log),
which PedalEnv does not: --pedal-bench runs bench/pedal_bench.cpp's same loop in C++ without the
recorder (one hour simulated, as the default --pedal-seconds), interleaved with the others, for the
like-for-like figure.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import time

import numpy as np

import satsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCENARIO = ROOT / "scenarios" / "gridworld" / "figure1.toml"
PEDAL_SCENARIO = ROOT / "scenarios" / "following" / "default.toml"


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


def pedal_settings(seconds):
    return {"phases.run": "train", "simulation.train_duration_s": seconds, "render.enabled": False}


def pedal_runner(seconds):
    """Decisions per second of the C++ runner's training (train_pedal), from its summary."""
    s = satsim.run(PEDAL_SCENARIO, set=pedal_settings(seconds), threads=1)
    return s["train_decisions"] / s["train_wall_seconds"]


def pedal_python_training(seconds):
    """The runner's training loop in Python on PedalEnv: decisions per second from reset() (as pedal_bench,
    the scenario's loading and population draw are left out)."""
    env = satsim.PedalEnv(PEDAL_SCENARIO, set=pedal_settings(seconds))
    rng = satsim.Rng(env.learner_seed)
    agent = satsim.SatisficingLearner(81, env.num_actions, seed=env.learner_seed, rng=rng, **env.learner_params)
    behaviour = satsim.TryEveryActionFirst(81, env.num_actions, env.min_tries_per_action)
    step, update, begin = env.step, agent.update, agent.begin_epoch
    t = time.perf_counter()
    s = env.reset()[1]["state_bin"]
    decisions = 0
    while True:
        a = behaviour(agent, s)
        _, r, terminated, truncated, info = step(a)
        if info["complete"]:
            begin(decisions)
            decisions += 1
            update(s, a, r, info["state_bin"], info["collision"] or terminated)
        if truncated:
            break
        s = env.reset()[1]["state_bin"] if terminated else info["state_bin"]
    return decisions / (time.perf_counter() - t)


def pedal_step_only(seconds):
    """PedalEnv.step(0) from a Python loop over the segment: decisions per second."""
    env = satsim.PedalEnv(PEDAL_SCENARIO, set=pedal_settings(seconds))
    step = env.step
    env.reset()
    n = 0
    t = time.perf_counter()
    while True:
        _, _, terminated, truncated, _ = step(0)
        n += 1
        if truncated:
            break
        if terminated:
            env.reset()
    return n / (time.perf_counter() - t)


def cxx_no_recorder(path):
    """bench/pedal_bench's BM_TrainPedalNoRecorder: decisions per second (one hour simulated)."""
    def run(_seconds):
        out = subprocess.run([path, "--benchmark_filter=NoRecorder", "--benchmark_format=json"], check=True,
                             capture_output=True, text=True).stdout
        return json.loads(out)["benchmarks"][0]["items_per_second"]
    return run


def pedal(args):
    """The pedal figures, interleaved repeat by repeat (the machine's load then hits all alike)."""
    cases = (("C++ runner training (satsim.run)", pedal_runner),
             ("PedalEnv training loop (Python)", pedal_python_training),
             ("PedalEnv.step(0) (Python loop)", pedal_step_only))
    if args.pedal_bench:
        cases += (("C++ training loop, no recorder (pedal_bench)", cxx_no_recorder(args.pedal_bench)),)
    runs = {name: [] for name, _ in cases}
    for _ in range(args.repeats):
        for name, f in cases:
            runs[name].append(f(args.pedal_seconds))
    for name, _ in cases:
        print(f"{name:48s} {statistics.median(runs[name]):8.0f} decisions/s  (runs: "
              + ", ".join(f"{r:.0f}" for r in runs[name]) + ")")
    ratio = statistics.median(runs[cases[1][0]]) / statistics.median(runs[cases[0][0]])
    print(f"{'PedalEnv training loop / C++ runner':48s} {ratio:8.3f}")
    if args.pedal_bench:
        ratio = statistics.median(runs[cases[1][0]]) / statistics.median(runs[cases[3][0]])
        print(f"{'PedalEnv training loop / C++ loop, no recorder':48s} {ratio:8.3f}")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--steps", type=int, default=1_000_000)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--pedal-seconds", type=float, default=3600, help="simulated training seconds per pedal run")
    p.add_argument("--pedal-only", action="store_true", help="only the PedalEnv figures")
    p.add_argument("--pedal-bench", help="build/bench/pedal_bench, for the C++ loop without the recorder")
    args = p.parse_args()
    grid = (("GridWorldEnv.step (Python loop)", env_step),
            ("GridWorldEnv.step_many (batches of 4096)", env_step_many),
            ("SatisficingLearner.act + update (Python loop)", act_update))
    for name, f in () if args.pedal_only else grid:
        rates = [f(args.steps) for _ in range(args.repeats)]
        print(f"{name:48s} {statistics.median(rates) / 1e6:6.2f} M steps/s  (runs: "
              + ", ".join(f"{r / 1e6:.2f}" for r in rates) + ")")
    pedal(args)


if __name__ == "__main__":
    main()
