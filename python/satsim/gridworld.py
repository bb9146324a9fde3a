"""satsim.GridWorldEnv: the Section 4 gridworld with the Gymnasium API shape."""

import json
import os

from . import _satsim
from ._env import EnvLifecycle
from ._toml import overrides, toml_value
from .spaces import Discrete

_SCENARIO_CAP = object()  # max_episode_steps default: the scenario's learning_step_cap


class GridWorldEnv(EnvLifecycle, _satsim._GridWorldCore):
    """The gridworld of ``satsim run`` (sim/gridworld: ``GridWorld::step``), one step per call.

    ``GridWorldEnv(scenario=None, *, map_text=None, rc=None, rewards=None, set=None, world=0,
    max_episode_steps=<the scenario's>, start="open", render_mode=None, rng=None)``

    - ``scenario``: a gridworld scenario file (``mode = "gridworld"``); ``set`` overrides its keys as
      ``satsim run --set`` does (``{"world.rc": 0.8}``); ``world`` picks one of its random worlds.
    - Or keyword arguments named as the scenario keys: ``map_text`` (the map, scenarios/maps/README.md),
      ``rc`` (``world.rc``, default 0.9) and ``rewards`` (a dict of ``goal``, ``collision``, ``step``,
      ``hazard``). Bad values raise ``satsim.InputError`` with the scenario reader's message.
    - Observation: the cell index (int, ``y * width + x``, y = 0 the SOUTH row);
      ``observation_space = Discrete(width * height)``. Action: 0 N, 1 S, 2 E, 3 W
      (``action_space = Discrete(4)``); anything else raises TypeError / ValueError.
    - ``reset(seed=None, options=None) -> (obs, info)``: a new episode from a uniformly drawn open cell
      (``start="open"``: the runner's learning epochs, one draw) or the map's S cell (``start="start"``:
      its test trials, no draw); ``options={"start": "open" | "start" | cell}`` for one episode.
    - ``step(action) -> (obs, reward, terminated, truncated, info)``: ``terminated`` when the goal is
      entered; ``truncated`` after ``max_episode_steps`` steps (default: the scenario's
      ``experiment.learning_step_cap``, 10**6 unless set; None: never). ``info`` has ``collided`` and
      ``hazard``. Stepping before ``reset()`` or after the episode ended raises ``satsim.ResetNeeded``.
    - ``step_many(actions)``: the same steps for an int array, in C++, until the actions run out or the
      episode ends; returns arrays ``(obs, rewards, terminated, truncated)`` of the steps taken.

    Seeding (as Gymnasium: after ``reset(seed=s)`` every step is a function of ``s`` and the actions):
    ``reset(seed=s)`` restarts the env's stream as the learning stream of a ``satsim run`` learner of
    seed ``s``, ``Rng(derive_named_seed(s, "learn"))``; each step takes one uniform draw. Before any seed
    the stream is that of learner 0 of ``world``: ``s = learner_seed(scenario seed, world, 0)``.
    ``rng=`` shares a ``satsim.Rng`` with a learner (e.g. ``rng=agent.rng``): both then draw from one
    stream in call order, exactly as a runner learner and its world do, so the learned tables match
    ``satsim run``'s bit for bit (python/tests/test_determinism.py).

    ``render()`` returns an RGB ``numpy.ndarray`` (H, W, 3) uint8 of the world and the episode's path,
    drawn by the project's OSMesa renderer (render/gridworld_picture.h), when ``render_mode="rgb_array"``;
    None when ``render_mode`` is None. ``close()`` releases the renderer.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario=None, *, map_text=None, rc=None, rewards=None, set=None, world=0,
                 max_episode_steps=_SCENARIO_CAP, start="open", render_mode=None, rng=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if max_episode_steps is _SCENARIO_CAP:
            cap = -2
        elif max_episode_steps is None:
            cap = -1
        elif isinstance(max_episode_steps, bool) or not isinstance(max_episode_steps, int) or max_episode_steps < 1:
            raise ValueError(f"max_episode_steps must be None or an int >= 1, got {max_episode_steps!r}")
        else:
            cap = max_episode_steps
        if not isinstance(world, int) or isinstance(world, bool):
            raise TypeError(f"world must be an int, got {type(world).__name__}")
        if rng is not None and not isinstance(rng, _satsim.Rng):
            raise TypeError(f"rng must be a satsim.Rng or None, got {type(rng).__name__}")
        pairs = overrides(set)
        if scenario is not None:
            if map_text is not None or rc is not None or rewards is not None:
                raise TypeError("GridWorldEnv: give a scenario file or map_text/rc/rewards, not both "
                                "(override a file's keys with set={...})")
            source, is_file, name = os.fspath(scenario), True, ""
        else:
            if map_text is None:
                raise TypeError("GridWorldEnv needs a scenario file or map_text=")
            if not isinstance(map_text, str):
                raise TypeError(f"map_text must be a str, got {type(map_text).__name__}")
            source = 'mode = "gridworld"\n[world]\nmap_text = ' + json.dumps(map_text) + "\n"
            is_file, name = False, "<GridWorldEnv>"
            if rc is not None:
                pairs.insert(0, ("world.rc", toml_value(rc, "rc")))
            if rewards is not None:
                if not isinstance(rewards, dict):
                    raise TypeError("rewards must be a dict such as {'goal': 1, 'collision': -1}")
                pairs[0:0] = [("rewards." + str(k), toml_value(v, "rewards." + str(k))) for k, v in rewards.items()]
        super().__init__(source, is_file, name, pairs, world, cap, start, render_mode is not None, rng)
        self.render_mode = render_mode
        self.action_space = Discrete(4)
        self.observation_space = Discrete(self.num_states)
        self.max_episode_steps = None if self._max_steps == 0 else self._max_steps
        self.spec = None

    def __repr__(self):
        return f"<GridWorldEnv {self.width}x{self.height} rc={self.rc}>"
