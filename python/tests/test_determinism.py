"""Python loops against `satsim run`: the same learner seed and steps give the same tables, byte for
byte, as the runner's table files; satsim.run gives the CLI's summary numbers."""

import json
import subprocess

import numpy as np

import satsim


def python_replication(scenario, algorithm_class, learner_index, epochs, **learner_kw):
    """The runner's learning loop (runner/gridworld/experiment.cpp train_and_test) in Python."""
    env = satsim.GridWorldEnv(scenario)
    seed = satsim.learner_seed(env.scenario_seed, 0, learner_index)
    agent = algorithm_class(env.observation_space.n, 4, seed=seed, **learner_kw)
    env = satsim.GridWorldEnv(scenario, rng=agent.rng)  # one stream, as the runner's learn_rng
    for epoch in range(epochs):
        agent.begin_epoch(epoch)
        s, _ = env.reset()
        while True:
            a = agent.act(s)
            s2, r, terminated, truncated, _ = env.step(a)
            agent.update(s, a, r, s2, terminated)
            if terminated or truncated:
                break
            s = s2
    return agent


def test_tables_match_the_runner_byte_for_byte(tiny_scenario, tmp_path):
    out = tmp_path / "out"
    satsim.run(tiny_scenario, out=out, threads=2)
    for k in range(2):
        sat = python_replication(tiny_scenario, satsim.SatisficingLearner, k, 200)
        sat.save(str(tmp_path / "sat.tables"))
        assert (tmp_path / "sat.tables").read_bytes() == (out / "tables" / f"satisficing_w0_l{k}.tables").read_bytes()
        soft = python_replication(tiny_scenario, satsim.QLearner, k, 200)
        soft.save(str(tmp_path / "soft.tables"))
        assert (tmp_path / "soft.tables").read_bytes() == (out / "tables" / f"softmax_w0_l{k}.tables").read_bytes()
    runner = satsim.load_learner(out / "tables" / "satisficing_w0_l0.tables")
    assert np.array_equal(runner.L, python_replication(tiny_scenario, satsim.SatisficingLearner, 0, 200).L)


def test_run_matches_the_cli(tiny_scenario, tmp_path, satsim_tool):
    summary = satsim.run(tiny_scenario, threads=1)
    cli_out = tmp_path / "cli"
    subprocess.run([satsim_tool, "run", str(tiny_scenario), "--out", str(cli_out), "--threads", "2", "--quiet"],
                   check=True, capture_output=True)
    cli = json.loads((cli_out / "summary.json").read_text())
    for s in (summary, cli):
        for a in s["algorithms"]:
            a.pop("wall_seconds")  # the only field that differs between identical runs
    assert summary == cli
    assert [a["algorithm"] for a in summary["algorithms"]] == ["satisficing", "softmax"]
    assert summary["satsim"]["version"] == satsim.__version__


def test_run_set_overrides(tiny_scenario):
    s = satsim.run(tiny_scenario, set={"experiment.epochs": 100, "experiment.test_every": 25})
    assert s["epochs"] == 100
