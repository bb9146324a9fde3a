"""Loading a learner of any algorithm from a table file."""

from . import _satsim

_CLASS_OF = {
    "satisficing": _satsim.SatisficingLearner,
    "softmax": _satsim.QLearner,
    "boltzmann": _satsim.QLearner,
    "epsilon_greedy": _satsim.QLearner,
    "greedy": _satsim.QLearner,
    "normalized_softmax": _satsim.NormalizedSoftmaxLearner,
    "normalized_boltzmann": _satsim.NormalizedSoftmaxLearner,
}


def load_learner(path, seed=None):
    """The learner of a table file (``satsim run``'s tables/*.tables or a ``save()``), of the class its
    ``algorithm`` line names. Raises ``satsim.InputError`` ("file:line:col: key: message") for a bad file."""
    return _CLASS_OF[_satsim._table_file_algorithm(str(path))].load(str(path), seed)
