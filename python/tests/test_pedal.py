"""satsim.PedalEnv: API shape, determinism, errors, and bit-for-bit agreement with `satsim run`'s
pedal training (runner/following/training.cpp train_pedal)."""

import numpy as np
import pytest

import satsim

# A short train-only run of the quick-start scenario: two simulated minutes.
SHORT_TRAINING = {"phases.run": "train", "simulation.train_duration_s": 120, "render.enabled": False}


@pytest.fixture
def default_scenario(source_dir):
    return source_dir / "scenarios" / "following" / "default.toml"


def train_like_the_runner(env):
    """train_pedal's loop in Python: one stream Rng(learner_seed) for the behaviour policy and the updates."""
    rng = satsim.Rng(env.learner_seed)
    agent = satsim.SatisficingLearner(env.num_states, env.num_actions, seed=env.learner_seed, rng=rng,
                                      **env.learner_params)
    behaviour = satsim.TryEveryActionFirst(env.num_states, env.num_actions, env.min_tries_per_action)
    _, info = env.reset()
    s = info["state_bin"]
    decisions = 0
    while True:
        a = behaviour(agent, s)
        _, r, terminated, truncated, info = env.step(a)
        if info["complete"]:  # a decision the segment's end cut short is dropped
            agent.begin_epoch(decisions)
            decisions += 1
            agent.update(s, a, r, info["state_bin"], info["collision"] or terminated)
        if truncated:
            break
        s = env.reset()[1]["state_bin"] if terminated else info["state_bin"]
    return agent, behaviour, decisions


def test_api_shape(default_scenario):
    env = satsim.PedalEnv(default_scenario, set=SHORT_TRAINING)
    assert env.action_space == satsim.Discrete(3)
    assert env.observation_space.shape == (7,)
    assert env.num_states == 81
    assert env.label == "training"
    assert env.duration_s == 120
    obs, info = env.reset()
    assert obs.dtype == np.float64 and obs.shape == (7,)
    assert obs in env.observation_space
    assert 0 <= info["state_bin"] < 81 and info["new_segment"] and info["episode"] == 0
    obs, r, terminated, truncated, info = env.step(0)
    assert isinstance(r, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert info["reward"] >= 0 and info["penalty"] <= 0 and info["reward"] + info["penalty"] == r
    for key in ("state_bin", "state", "complete", "collision", "steps", "end_time_s", "effort_N",
                "reversal_rate_per_s", "impedance_N", "comfortable", "force_off_gas", "danger_share"):
        assert key in info
    assert info["steps"] >= 1 and info["end_time_s"] == pytest.approx(info["steps"] * env.dt_s)
    assert env.decisions == 1 and env.state_bin == info["state_bin"]
    assert env.render() is None
    assert env.scenario_seeds == env.seeds


def test_same_seed_and_actions_same_observations(default_scenario):
    def roll(seed):
        env = satsim.PedalEnv(default_scenario, set=SHORT_TRAINING)
        env.reset(seed=seed)
        out = []
        for k in range(60):
            obs, r, terminated, truncated, info = env.step(k % 3)
            out.append((obs.tobytes(), r, info["state_bin"], info["steps"]))
            if truncated:
                break
            if terminated:
                env.reset()
        return out

    assert roll(7) == roll(7)
    assert roll(7) != roll(8)


def test_training_reproduces_the_runner_tables(default_scenario, tmp_path):
    out = tmp_path / "out"
    summary = satsim.run(default_scenario, set=SHORT_TRAINING, out=out, threads=1)
    env = satsim.PedalEnv(default_scenario, set=SHORT_TRAINING)
    agent, behaviour, decisions = train_like_the_runner(env)
    agent.save(str(tmp_path / "pedal.tables"))
    assert (tmp_path / "pedal.tables").read_bytes() == (out / "tables" / "pedal.tables").read_bytes()
    assert decisions == summary["train_decisions"]
    visited = sum(behaviour.visits(s) > 0 for s in range(81))
    assert visited == summary["train_states_visited"]


def test_subject_segments(default_scenario):
    haptic = satsim.PedalEnv(default_scenario, segment=("subject", 2, "haptic"))
    passive = satsim.PedalEnv(default_scenario, segment=("subject", 2, "passive"))
    assert haptic.label == "subject 2, haptic segment"
    assert {haptic.segment_position, passive.segment_position} == {0, 1}
    assert haptic.scenario_seeds == passive.scenario_seeds  # phases.test.common_seeds (default true)
    assert haptic.duration_s == 600
    own = {"phases.test.common_seeds": False}
    first = 2 * haptic.segment_position + passive.segment_position - 1  # 0: haptic first
    seeds = [satsim.PedalEnv(default_scenario, set=own, segment=("subject", 2, c)).scenario_seeds
             for c in ("haptic", "passive")]
    assert seeds[0] != seeds[1]
    assert seeds[first] == haptic.scenario_seeds  # position 0 keeps the common seeds


def test_reset_continues_after_a_collision_and_truncation_needs_reset(default_scenario):
    # With end_episode a collision ends the episode; the scenario's seeds meet one within 40 s.
    env = satsim.PedalEnv(default_scenario, set={"simulation.train_duration_s": 40, "road.on_collision": "end_episode"})
    env.reset()
    terminations = 0
    truncated = False
    while not truncated:
        _, _, terminated, truncated, info = env.step(0)
        if terminated and not truncated:
            terminations += 1
            assert info["collision"]
            with pytest.raises(satsim.ResetNeeded, match="reset\\(\\) continues the segment"):
                env.step(0)
            t = env.segment_time_s
            _, info = env.reset()
            assert not info["new_segment"] and info["episode"] == terminations
            assert info["segment_time_s"] == t  # the clock runs on
    assert terminations >= 1
    with pytest.raises(satsim.ResetNeeded, match="segment's time is over"):
        env.step(0)
    _, info = env.reset()
    assert info["new_segment"] and info["segment_time_s"] == 0 and info["episode"] == 0
    assert env.seeds != env.scenario_seeds  # the next segment's seeds
    env.reset(seed=5)
    assert env.seeds == (satsim.derive_named_seed(5, "pedal_sim"), satsim.derive_named_seed(5, "pedal_lead"))


def test_bad_input(default_scenario, source_dir):
    env = satsim.PedalEnv(default_scenario, set=SHORT_TRAINING)
    with pytest.raises(satsim.ResetNeeded, match="no segment has started"):
        env.step(0)
    env.reset()
    with pytest.raises(ValueError, match=r"action must be in \[0, 3\)"):
        env.step(3)
    with pytest.raises(ValueError):
        env.step(-1)
    with pytest.raises(TypeError, match="action must be an int"):
        env.step(1.0)
    with pytest.raises(TypeError):
        env.step(True)
    with pytest.raises(ValueError, match="unknown option"):
        env.reset(options={"start": 1})
    with pytest.raises(satsim.InputError, match="car-following scenario"):
        satsim.PedalEnv(source_dir / "scenarios" / "gridworld" / "figure1.toml")
    with pytest.raises(satsim.InputError):
        satsim.PedalEnv(default_scenario, set={"simulation.train_duration_s": -1})
    with pytest.raises(ValueError, match="must be in \\[1, 12\\]"):
        satsim.PedalEnv(default_scenario, segment=("subject", 13, "haptic"))
    with pytest.raises(ValueError, match="'haptic' or 'passive'"):
        satsim.PedalEnv(default_scenario, segment=("subject", 1, "both"))
    with pytest.raises(ValueError, match="segment must be"):
        satsim.PedalEnv(default_scenario, segment="test")
    with pytest.raises(ValueError, match="render_mode"):
        satsim.PedalEnv(default_scenario, render_mode="human")


def test_render(default_scenario):
    env = satsim.PedalEnv(default_scenario, set={**SHORT_TRAINING, "render.width": 160, "render.height": 90},
                          render_mode="rgb_array")
    with pytest.raises(satsim.ResetNeeded):
        env.render()
    env.reset(seed=1)
    first = env.render()
    assert first.shape == (90, 160, 3) and first.dtype == np.uint8
    for _ in range(5):
        env.step(2)
    later = env.render()
    assert later.shape == first.shape and not np.array_equal(first, later)
    env.close()


def test_policy_and_behaviour_policy():
    agent = satsim.SatisficingLearner(81, 3, seed=3)
    assert agent.policy() == [0] * 81  # nothing learned: no force is strongly satisficing everywhere
    b = satsim.TryEveryActionFirst(81, 3, 2)
    tried = [b(agent, 5) for _ in range(6)]
    assert sorted(tried) == [0, 0, 1, 1, 2, 2] and b.tries(5, 1) == 2 and b.visits(5) == 6
    with pytest.raises(ValueError, match="made for 81 states"):
        b(satsim.SatisficingLearner(10, 3), 0)


def test_subject_segment_reproduces_the_runner_log(default_scenario, tmp_path):
    """Subject 1's haptic segment driven by the learned policy (the runner's run_subject loop) matches the
    runner's segment log at every logged step that ends a decision."""
    import csv

    settings = {"simulation.train_duration_s": 120, "simulation.test_duration_s": 60, "phases.test.subjects": 1,
                "render.enabled": False, "output.segment_logs": True}
    out = tmp_path / "out"
    satsim.run(default_scenario, set=settings, out=out, threads=1)
    agent, _, _ = train_like_the_runner(satsim.PedalEnv(default_scenario, set=settings))
    policy = agent.policy()
    env = satsim.PedalEnv(default_scenario, set=settings, segment=("subject", 1, "haptic"))
    rows = {}
    with open(out / "logs" / "subject_01_haptic.csv") as f:
        for row in csv.DictReader(f):
            rows[round(float(row["time_s"]) / env.dt_s)] = row
    s = env.reset()[1]["state_bin"]
    matched = 0
    held = {}  # physics step (1-based) -> the action held on it
    while True:
        a = policy[s]
        start = env.physics_steps
        obs, _, terminated, truncated, info = env.step(a)
        held.update((k, a) for k in range(start + 1, env.physics_steps + 1))
        row = rows.get(round(info["end_time_s"] / env.dt_s))
        if row is not None and not terminated:  # log times are the episode's own; no collision here
            assert int(row["state_bin"]) == info["state_bin"] and int(row["action"]) == a
            assert float(row["gap_m"]) == pytest.approx(obs[4], rel=1e-8)
            assert float(row["ego_speed_mps"]) == pytest.approx(obs[2], rel=1e-8)
            matched += 1
        if truncated:
            break
        s = env.reset()[1]["state_bin"] if terminated else info["state_bin"]
    assert matched >= 3
    assert len(rows) == 600 and all(int(row["action"]) == held[k] for k, row in rows.items())
    assert any(a != 0 for a in held.values())
