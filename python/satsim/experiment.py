"""satsim.run and satsim.validate: what the tool's ``run`` and ``validate`` commands do."""

import json
import os

from . import _satsim
from ._toml import overrides


def run(path, set=None, threads=0, out=None, force=False):
    """Runs a scenario file as ``satsim run`` does and returns its summary (the parsed ``summary.json``).

    ``set``: overrides as ``--set`` (``{"experiment.epochs": 200}``); ``threads``: worker threads
    (0 = one per core; results do not depend on it); ``out``: a folder to write every output into,
    replaced whole as ``--out`` does (None: nothing is written); ``force``: as ``--force``.
    Raises ``satsim.InputError`` for bad input. No progress line, no checkpoints; Ctrl-C is seen
    only when the run ends.
    """
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 0:
        raise ValueError(f"threads must be an int >= 0 (0: one per core), got {threads!r}")
    text = _satsim._run(os.fspath(path), overrides(set), threads, "" if out is None else os.fspath(out), bool(force))
    return json.loads(text)


def validate(path, set=None):
    """Checks a scenario or sweep file as ``satsim validate`` does; raises ``satsim.InputError`` carrying
    the tool's located one-line message ("file:line:col: key: message"). Returns None for a scenario
    file, the number of runs for a sweep file."""
    return _satsim._validate(os.fspath(path), overrides(set))
