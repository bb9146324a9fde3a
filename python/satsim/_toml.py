"""Python values as TOML value text, for ``set={...}`` overrides (the CLI's ``--set key=value``)."""

import json
import math
import numbers


def toml_value(value, key):
    """The TOML text of `value`: bool, int, float, str, or a list of those."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        v = float(value)
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(value, str):
        return json.dumps(value)  # a JSON string is a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_value(v, key) for v in value) + "]"
    raise TypeError(f"set[{key!r}]: a value must be a bool, int, float, str or list, got {type(value).__name__}")


def overrides(set_dict):
    """``{"key.path": value}`` as a list of (key, TOML text) pairs, in the dict's order."""
    if set_dict is None:
        return []
    if not isinstance(set_dict, dict):
        raise TypeError(f"set must be a dict of scenario keys to values, got {type(set_dict).__name__}")
    pairs = []
    for key, value in set_dict.items():
        if not isinstance(key, str) or not key:
            raise TypeError(f"set: keys must be non-empty strings such as 'learner.gamma', got {key!r}")
        pairs.append((key, toml_value(value, key)))
    return pairs
