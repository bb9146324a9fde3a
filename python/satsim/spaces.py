"""Spaces with the fields of Gymnasium's ``Discrete`` and ``Box`` (gymnasium is not needed).

Each space samples from its own ``numpy.random.Generator`` (``seed()`` resets it), apart from
any environment's stream: sampling an action never changes what the environment does.
"""

import numpy as np


class Space:
    """Base of the spaces: ``shape``, ``dtype``, ``np_random``, ``seed()``, ``sample()``, ``contains()``."""

    def __init__(self, shape, dtype, seed=None):
        self.shape = None if shape is None else tuple(int(d) for d in shape)
        self.dtype = None if dtype is None else np.dtype(dtype)
        self._np_random = None
        if seed is not None:
            self.seed(seed)

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed(None)
        return self._np_random

    def seed(self, seed=None):
        """Seeds the sampler (None: numpy's fresh entropy, as Gymnasium); returns ``[seed]``."""
        self._np_random = np.random.default_rng(seed)
        return [seed]

    def __contains__(self, x):
        return self.contains(x)


class Discrete(Space):
    """The integers ``start .. start + n - 1`` (Gymnasium's ``Discrete(n, seed=None, start=0)``)."""

    def __init__(self, n, seed=None, start=0):
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1:
            raise ValueError(f"Discrete(n): n must be an int >= 1, got {n!r}")
        self.n = np.int64(n)
        self.start = np.int64(start)
        super().__init__((), np.int64, seed)

    def sample(self, mask=None):
        if mask is not None:
            mask = np.asarray(mask, dtype=np.int8)
            if mask.shape != (int(self.n),):
                raise ValueError(f"Discrete.sample(mask): mask must have shape ({int(self.n)},)")
            allowed = np.flatnonzero(mask)
            if allowed.size == 0:
                return self.start
            return self.start + np.int64(self.np_random.choice(allowed))
        return self.start + np.int64(self.np_random.integers(int(self.n)))

    def contains(self, x):
        if isinstance(x, bool):
            return False
        if isinstance(x, (int, np.integer)):
            v = int(x)
        elif isinstance(x, np.ndarray) and x.shape == () and np.issubdtype(x.dtype, np.integer):
            v = int(x)
        else:
            return False
        return int(self.start) <= v < int(self.start + self.n)

    def __repr__(self):
        return f"Discrete({int(self.n)})" if self.start == 0 else f"Discrete({int(self.n)}, start={int(self.start)})"

    def __eq__(self, other):
        return isinstance(other, Discrete) and self.n == other.n and self.start == other.start


class Box(Space):
    """An (optionally bounded) box in R^n (Gymnasium's ``Box(low, high, shape=None, dtype=np.float32)``)."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        dtype = np.dtype(dtype)
        if shape is None:
            shape = np.broadcast(np.asarray(low), np.asarray(high)).shape
        shape = tuple(int(d) for d in shape)
        self.low = np.broadcast_to(np.asarray(low, dtype=dtype), shape).copy()
        self.high = np.broadcast_to(np.asarray(high, dtype=dtype), shape).copy()
        if np.any(self.low > self.high):
            raise ValueError("Box: low must be <= high everywhere")
        super().__init__(shape, dtype, seed)

    def is_bounded(self, manner="both"):
        below, above = np.all(np.isfinite(self.low)), np.all(np.isfinite(self.high))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        """Uniform where bounded, exponential / normal toward an open side (as Gymnasium)."""
        lo, hi = self.low.astype(np.float64), self.high.astype(np.float64)
        r = self.np_random
        out = np.empty(self.shape, dtype=np.float64)
        both = np.isfinite(lo) & np.isfinite(hi)
        lower_only = np.isfinite(lo) & ~np.isfinite(hi)
        upper_only = ~np.isfinite(lo) & np.isfinite(hi)
        neither = ~np.isfinite(lo) & ~np.isfinite(hi)
        out[both] = r.uniform(lo[both], hi[both])
        out[lower_only] = lo[lower_only] + r.exponential(size=int(lower_only.sum()))
        out[upper_only] = hi[upper_only] - r.exponential(size=int(upper_only.sum()))
        out[neither] = r.normal(size=int(neither.sum()))
        if np.issubdtype(self.dtype, np.integer):
            out = np.floor(out)
        return out.astype(self.dtype)

    def contains(self, x):
        if not isinstance(x, np.ndarray):
            try:
                x = np.asarray(x, dtype=self.dtype)
            except (ValueError, TypeError):
                return False
        return bool(x.shape == self.shape and np.can_cast(x.dtype, self.dtype, casting="same_kind")
                    and np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"

    def __eq__(self, other):
        return (isinstance(other, Box) and self.shape == other.shape and self.dtype == other.dtype
                and np.array_equal(self.low, other.low) and np.array_equal(self.high, other.high))
