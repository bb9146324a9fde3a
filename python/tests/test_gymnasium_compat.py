"""satsim.gymnasium_compat against a fake `gymnasium` (the real one is not packaged for Debian 12)."""

import importlib
import sys
import types

import numpy as np
import pytest

import satsim
from conftest import FIGURE1_MAP


@pytest.fixture
def fake_gymnasium(monkeypatch):
    gym = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")

    class Env:
        np_random_seeded = None

        def reset(self, *, seed=None, options=None):
            self.np_random_seeded = seed

    class Discrete:
        def __init__(self, n, start=0):
            self.n, self.start = n, start

    class Box:
        def __init__(self, low, high, shape=None, dtype=np.float32):
            self.low, self.high, self.shape, self.dtype = low, high, shape, dtype

    spaces.Discrete, spaces.Box = Discrete, Box
    gym.Env, gym.spaces = Env, spaces
    monkeypatch.setitem(sys.modules, "gymnasium", gym)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", spaces)
    monkeypatch.delitem(sys.modules, "satsim.gymnasium_compat", raising=False)
    yield gym
    sys.modules.pop("satsim.gymnasium_compat", None)


def test_wrapper_is_a_gymnasium_env(fake_gymnasium):
    compat = importlib.import_module("satsim.gymnasium_compat")
    env = compat.GridWorldEnv(map_text=FIGURE1_MAP, render_mode="rgb_array")
    assert isinstance(env, fake_gymnasium.Env)
    assert isinstance(env.action_space, fake_gymnasium.spaces.Discrete) and env.action_space.n == 4
    assert env.observation_space.n == 24
    obs, info = env.reset(seed=4)
    assert env.np_random_seeded == 4
    plain = satsim.GridWorldEnv(map_text=FIGURE1_MAP)
    assert plain.reset(seed=4)[0] == obs
    for a in [0, 2, 2, 1, 3]:
        assert env.step(a)[:4] == plain.step(a)[:4]
    assert env.render().shape[2] == 3
    env.close()


def test_pedal_wrapper(fake_gymnasium, source_dir):
    compat = importlib.import_module("satsim.gymnasium_compat")
    scenario = source_dir / "scenarios" / "following" / "default.toml"
    env = compat.PedalEnv(scenario, set={"simulation.train_duration_s": 30})
    assert isinstance(env, fake_gymnasium.Env)
    assert isinstance(env.observation_space, fake_gymnasium.spaces.Box) and env.observation_space.shape == (7,)
    assert env.action_space.n == 3
    plain = satsim.PedalEnv(scenario, set={"simulation.train_duration_s": 30})
    assert np.array_equal(env.reset(seed=2)[0], plain.reset(seed=2)[0])
    for a in [0, 1, 2, 0]:
        got, want = env.step(a), plain.step(a)
        assert np.array_equal(got[0], want[0]) and got[1:4] == want[1:4]
    env.close()


def test_without_gymnasium_the_import_says_so(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import gymnasium -> ImportError
    monkeypatch.delitem(sys.modules, "satsim.gymnasium_compat", raising=False)
    with pytest.raises(ImportError, match="needs the gymnasium package"):
        importlib.import_module("satsim.gymnasium_compat")
    sys.modules.pop("satsim.gymnasium_compat", None)
