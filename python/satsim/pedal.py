"""satsim.PedalEnv: the Section 5 haptic gas pedal as a decision-level environment, Gymnasium API shape."""

import os

import numpy as np

from . import _satsim
from ._env import EnvLifecycle
from ._toml import overrides
from .spaces import Box, Discrete

OBSERVATION_NAMES = ("headway_s", "inverse_ttc_per_s", "ego_speed_mps", "lead_speed_mps", "gap_m",
                     "pedal_position", "foot_force_N")


def _segment_args(segment):
    if segment == "training":
        return "training", 0, ""
    if isinstance(segment, tuple) and len(segment) == 3 and segment[0] == "subject":
        _, i, condition = segment
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)):
            raise TypeError(f"segment=('subject', i, condition): i must be an int, got {type(i).__name__}")
        if not isinstance(condition, str):
            raise TypeError("segment=('subject', i, condition): condition must be 'haptic' or 'passive'")
        return "subject", int(i), condition
    raise ValueError(f"segment must be 'training' or ('subject', i, 'haptic' | 'passive'), got {segment!r}")


class PedalEnv(EnvLifecycle, _satsim._PedalEnvCore):
    """One car-following segment of ``satsim run`` (sim/car/pedal_env.h), one learner decision per step.

    ``PedalEnv(scenario, set=None, segment="training", render_mode=None)``

    - ``scenario``: a car-following scenario file (``mode = "car_following"``; another mode raises
      ``satsim.InputError``); ``set`` overrides its keys as ``satsim run --set`` does.
    - ``segment``: ``"training"`` (the runner's training segment: its trainer, hold and duration) or
      ``("subject", i, "haptic" | "passive")`` (subject i's test segment, 1 <= i <= phases.test.subjects).
      The model and seeds are the runner's own (runner/following/env.h); the passive segment is the one
      the runner drives with action 0 throughout.
    - Action: the haptic level, ``action_space = Discrete(3)`` (0 no force, 1 small, 2 large), held for
      one decision (at least the scenario's hold, until the state bin changes, at most max_hold_s).
      Anything else raises TypeError / ValueError.
    - Observation: a float64 vector ``(headway_s, inverse_ttc_per_s, ego_speed_mps, lead_speed_mps,
      gap_m, pedal_position, foot_force_N)`` (``OBSERVATION_NAMES``), ``observation_space = Box(7,)``;
      the 9 x 9 state bin the tabular learner uses (0..80, headway bin * 9 + iTTC bin) is
      ``info["state_bin"]`` (also ``env.state_bin``).
    - ``step(action) -> (obs, reward, terminated, truncated, info)``: ``reward`` is the reinforcer the
      runner feeds its learner (reward + penalty). ``info``: ``reward`` (>= 0) and ``penalty`` (<= 0), the
      dichotomous pair; ``state_bin`` (after), ``state`` (before), ``complete`` (False: the segment's end cut
      the decision short; the runner learns nothing from it, and its reward is 0), ``collision``,
      ``steps`` (physics steps held), ``end_time_s`` (segment time), the comfort measures ``effort_N``,
      ``reversal_rate_per_s``, ``impedance_N``, ``comfortable``, and ``force_off_gas``, ``danger_share``.
      The runner's update is ``learner.update(state, action, reward, info["state_bin"],
      info["collision"] or terminated)`` when ``info["complete"]``.
    - ``terminated``: a collision ended the episode (EndEpisode). ``truncated``: the segment's time is over.

    Episodes and segments: a segment (the runner's training run or test segment) is a stretch of simulated
    time holding one or more episodes. ``reset()`` after a ``terminated`` step with time left continues
    the segment as the runner does (``PedalEnv::reset()``: a fresh scene, the clock running on,
    ``info["new_segment"] = False``). Every other reset starts a segment at time 0: the first one with the
    scenario's seeds (so the same actions give the runner's decisions bit for bit), later ones with seeds
    derived from the previous segment's (``derive_named_seed(sim, "next_segment")``, same for lead);
    ``options={"new_segment": True}`` forces one. Stepping before ``reset()``, after ``terminated`` or
    after ``truncated`` raises ``satsim.ResetNeeded``.

    Seeding: ``reset(seed=s)`` starts a segment with ``PedalSeeds(sim=derive_named_seed(s, "pedal_sim"),
    lead=derive_named_seed(s, "pedal_lead"))``; every later step is then a function of ``s`` and the
    actions. The environment draws nothing from a learner's stream.

    For the runner's training: ``learner_seed`` (the runner's learner stream is ``Rng(learner_seed)``),
    ``learner_params`` (SatisficingLearner keyword arguments), ``min_tries_per_action`` (for
    ``satsim.TryEveryActionFirst``); see examples/python/train_pedal.py.

    ``render()`` returns an RGB ``numpy.ndarray`` (H, W, 3) uint8 of the current scene with the HUD, drawn
    as the runner's snapshots (render/car_scene.h, the scenario's render.width/height/camera), when
    ``render_mode="rgb_array"``; None when ``render_mode`` is None. ``close()`` releases the renderer.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario, set=None, segment="training", render_mode=None):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        kind, subject, condition = _segment_args(segment)
        super().__init__(os.fspath(scenario), overrides(set), kind, subject, condition, render_mode is not None)
        self.render_mode = render_mode
        self.segment = segment
        self.action_space = Discrete(self.num_actions)
        low = np.full(7, -np.inf)
        high = np.full(7, np.inf)
        low[5], high[5] = 0.0, 1.0  # pedal position
        self.observation_space = Box(low, high, dtype=np.float64)
        self.spec = None

    def __repr__(self):
        return f"<PedalEnv {self.label}, {self.duration_s:g} s>"
