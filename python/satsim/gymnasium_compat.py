"""Gymnasium wrappers of the satsim environments, for code that checks ``isinstance(env, gymnasium.Env)``.

``satsim.gymnasium_compat.GridWorldEnv`` (``PedalEnv``) subclasses ``gymnasium.Env`` when gymnasium can
be imported, and holds a ``satsim.GridWorldEnv`` (``satsim.PedalEnv``); its spaces are gymnasium's own
``Discrete`` / ``Box``. Without gymnasium,
importing this module raises ImportError naming what is missing; ``satsim.GridWorldEnv`` itself never
needs gymnasium.
"""

try:
    import gymnasium
except ImportError as e:  # pragma: no cover - the tests inject a fake gymnasium
    raise ImportError("satsim.gymnasium_compat needs the gymnasium package; satsim.GridWorldEnv "
                      "has the same API without it") from e

from . import gridworld as _gridworld
from . import pedal as _pedal


def _space(space):
    """A satsim space as the gymnasium space of the same fields."""
    from . import spaces
    if isinstance(space, spaces.Discrete):
        return gymnasium.spaces.Discrete(int(space.n), start=int(space.start))
    if isinstance(space, spaces.Box):
        return gymnasium.spaces.Box(space.low, space.high, space.shape, space.dtype)
    raise TypeError(f"no gymnasium space for {space!r}")


class SatsimEnv(gymnasium.Env):
    """A gymnasium.Env around any satsim environment (``inner``): reset, step, render and close pass
    through; the spaces are converted to gymnasium's."""

    def __init__(self, inner):
        self.inner = inner
        self.action_space = _space(inner.action_space)
        self.observation_space = _space(inner.observation_space)
        self.render_mode = inner.render_mode
        self.metadata = type(inner).metadata

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)  # gymnasium's np_random, as its own envs do
        return self.inner.reset(seed=seed, options=options)

    def step(self, action):
        return self.inner.step(action)

    def render(self):
        return self.inner.render()

    def close(self):
        self.inner.close()


class GridWorldEnv(SatsimEnv):
    """``satsim.GridWorldEnv(*args, **kwargs)`` as a gymnasium.Env."""

    def __init__(self, *args, **kwargs):
        super().__init__(_gridworld.GridWorldEnv(*args, **kwargs))


class PedalEnv(SatsimEnv):
    """``satsim.PedalEnv(*args, **kwargs)`` as a gymnasium.Env."""

    def __init__(self, *args, **kwargs):
        super().__init__(_pedal.PedalEnv(*args, **kwargs))
