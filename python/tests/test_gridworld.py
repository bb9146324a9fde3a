import numpy as np
import pytest

import satsim
from conftest import FIGURE1_MAP, SOURCE_DIR

FIGURE1 = SOURCE_DIR / "scenarios" / "gridworld" / "figure1.toml"


def make(**kw):
    return satsim.GridWorldEnv(map_text=FIGURE1_MAP, **kw)


def test_api_shape():
    env = satsim.GridWorldEnv(FIGURE1)
    assert env.action_space == satsim.Discrete(4)
    assert env.observation_space.n == env.width * env.height == 24
    obs, info = env.reset(seed=1)
    assert isinstance(obs, int) and isinstance(info, dict) and env.observation_space.contains(obs)
    result = env.step(0)
    assert len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert isinstance(obs, int) and isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert set(info) == {"collided", "hazard"}
    assert env.render() is None  # render_mode None
    assert env.metadata["render_modes"] == ["rgb_array"]
    env.close()


def test_start_modes_and_cells():
    env = make(start="start")
    obs, _ = env.reset(seed=0)
    assert obs == env.start_state == 0  # S is the SW corner, cell 0
    assert env.cell_xy(env.goal_state) == (5, 1)
    obs, _ = env.reset(options={"start": 7})
    assert obs == 7
    opened = {env.reset(options={"start": "open"})[0] for _ in range(200)}
    assert opened == set(env.open_cells)


def test_same_seed_same_actions_same_steps():
    actions = np.random.default_rng(0).integers(4, size=500)

    def roll(seed):
        env = make()
        out = [env.reset(seed=seed)[0]]
        for a in actions:
            obs, r, term, trunc, _ = env.step(int(a))
            out.append((obs, r, term))
            if term or trunc:
                out.append(env.reset()[0])
        return out

    assert roll(11) == roll(11)
    assert roll(11) != roll(12)


def test_reset_seed_is_the_runner_learning_stream():
    # reset(seed=s) restarts the stream as Rng(derive_named_seed(s, "learn")): the start draw is below(#open).
    env = make()
    obs, _ = env.reset(seed=42)
    rng = satsim.Rng(satsim.derive_named_seed(42, "learn"))
    assert obs == env.open_cells[rng.below(len(env.open_cells))]
    assert env.rng == rng


def test_kwargs_rc_rewards():
    env = make(rc=1.0, rewards={"goal": 5, "collision": -2, "step": -0.5}, start="start")
    env.reset(seed=0)
    obs, r, term, trunc, info = env.step(1)  # South from the SW corner: the border
    assert obs == 0 and info["collided"] and r == -2.5
    assert env.rewards == {"goal": 5.0, "collision": -2.0, "step": -0.5, "hazard": -1.0}


def test_goal_terminates_and_then_step_raises():
    env = make(rc=1.0)
    env.reset(options={"start": env.goal_state - 6})  # (5, 0), under the goal
    obs, r, term, trunc, _ = env.step(0)
    assert (obs, r, term, trunc) == (env.goal_state, 1.0, True, False)
    with pytest.raises(satsim.ResetNeeded, match="terminated .* call reset"):
        env.step(0)
    env.reset()
    env.step(0)  # fine again


def test_step_before_reset_raises():
    with pytest.raises(satsim.ResetNeeded, match="no episode has started"):
        make().step(0)


def test_truncation_at_the_cap():
    env = make(max_episode_steps=3, rc=1.0, start="start")
    env.reset()
    assert [env.step(1)[3] for _ in range(3)] == [False, False, True]
    with pytest.raises(satsim.ResetNeeded, match="truncated at max_episode_steps = 3"):
        env.step(1)
    assert satsim.GridWorldEnv(FIGURE1).max_episode_steps == 1000000  # the scenario's learning_step_cap
    assert satsim.GridWorldEnv(FIGURE1, set={"experiment.learning_step_cap": 50}).max_episode_steps == 50
    assert make(max_episode_steps=None).max_episode_steps is None


@pytest.mark.parametrize("action,error,text", [
    (4, ValueError, r"action must be in \[0, 4\).*got 4"),
    (-1, ValueError, r"got -1"),
    (2**70, ValueError, r"got 1180591620717411303424"),
    (1.0, TypeError, r"action must be an int .* got float 1.0"),
    ("N", TypeError, r"got str 'N'"),
    (True, TypeError, r"got bool True"),
    (None, TypeError, r"got NoneType"),
])
def test_bad_actions(action, error, text):
    env = make()
    env.reset(seed=0)
    with pytest.raises(error, match=text):
        env.step(action)
    env.step(np.int64(2))  # numpy ints are fine, and the episode goes on


@pytest.mark.parametrize("seed,error", [(-1, ValueError), (2**64, ValueError), (1.5, TypeError), ("1", TypeError)])
def test_bad_seeds(seed, error):
    with pytest.raises(error, match=r"seed.*must be an int in \[0, 2\*\*64\)"):
        make().reset(seed=seed)


def test_bad_options_and_arguments():
    env = make()
    with pytest.raises(ValueError, match="unknown option 'begin'"):
        env.reset(options={"begin": 0})
    with pytest.raises(ValueError, match="must be an open cell"):
        env.reset(options={"start": env.goal_state})
    with pytest.raises(ValueError, match="start must be 'open'"):
        make(start="random")
    with pytest.raises(ValueError, match="render_mode"):
        make(render_mode="human")
    with pytest.raises(TypeError, match="not both"):
        satsim.GridWorldEnv(FIGURE1, rc=0.5)


def test_bad_scenario_values_are_input_errors():
    with pytest.raises(satsim.InputError, match=r"world.rc") as e:
        make(rc=1.5)
    assert e.value.key == "world.rc" and isinstance(e.value, ValueError)
    with pytest.raises(satsim.InputError, match=r"rewards.gaol"):
        make(rewards={"gaol": 1})
    with pytest.raises(satsim.InputError, match=r"world.map_text: line 1, column 3 of the text: unknown map character 'x'"):
        satsim.GridWorldEnv(map_text="S.x\n..G\n")
    with pytest.raises(satsim.InputError, match=r"experiment.epoch\b"):
        satsim.GridWorldEnv(FIGURE1, set={"experiment.epoch": 3})


def test_step_many_matches_step():
    actions = np.random.default_rng(1).integers(4, size=300)
    a, b = make(), make()
    a.reset(seed=9)
    b.reset(seed=9)
    obs, rew, term, trunc = a.step_many(actions)
    expect = []
    for x in actions[: len(obs)]:
        o, r, te, tr, _ = b.step(int(x))
        expect.append((o, r, te, tr))
    assert list(zip(obs.tolist(), rew.tolist(), term.tolist(), trunc.tolist())) == expect
    with pytest.raises(ValueError, match=r"actions\[1\] = 7"):
        make().step_many(np.array([0, 7]))


def test_render_rgb_array():
    env = make(render_mode="rgb_array")
    env.reset(seed=3)
    for _ in range(5):
        env.step(2)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[0] > 4 * 8 and frame.shape[1] > 6 * 8
    assert np.array_equal(frame, env.render())  # the same state draws the same bytes
    env.close()
    assert np.array_equal(frame, env.render())  # a new renderer draws the same bytes too
