"""satsim: a testbed for satisficing Q-learning, from Python.

Environments with the Gymnasium API shape (no gymnasium needed): ``GridWorldEnv``, ``PedalEnv``.
Learners: ``SatisficingLearner``, ``QLearner``, ``NormalizedSoftmaxLearner``; the runner's pedal
behaviour policy ``TryEveryActionFirst``.
Whole experiments: ``run`` and ``validate`` (what ``satsim run`` / ``satsim validate`` do).
Pictures: ``write_png`` (an env's ``render()`` array to a PNG file). Spaces: ``Discrete``, ``Box``. Streams: ``Rng``, ``learner_seed``, ``derive_named_seed``.
Errors: ``InputError`` (a ValueError carrying the tool's located one-line message),
``NumericalError``, ``ResetNeeded``. ``satsim.gymnasium_compat`` subclasses gymnasium.Env when
gymnasium is installed. See the README's "Python" section.
"""

from ._satsim import (  # noqa: F401  (the compiled part)
    __version__,
    InputError,
    NumericalError,
    NormalizedSoftmaxLearner,
    QLearner,
    ResetNeeded,
    Rng,
    SatisficingLearner,
    TryEveryActionFirst,
    derive_named_seed,
    learner_seed,
    write_png,
)
from .spaces import Box, Discrete, Space  # noqa: F401
from .gridworld import GridWorldEnv  # noqa: F401
from .pedal import PedalEnv  # noqa: F401
from .learners import load_learner  # noqa: F401
from .experiment import run, validate  # noqa: F401

__all__ = [
    "Box", "Discrete", "GridWorldEnv", "InputError", "NormalizedSoftmaxLearner", "NumericalError",
    "PedalEnv", "QLearner", "ResetNeeded", "Rng", "SatisficingLearner", "Space", "TryEveryActionFirst",
    "derive_named_seed", "learner_seed", "load_learner", "run", "validate", "write_png", "__version__",
]
