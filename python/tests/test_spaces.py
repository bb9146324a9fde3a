import numpy as np
import pytest

import satsim


def test_discrete_fields_sample_contains_seed():
    d = satsim.Discrete(4)
    assert d.n == 4 and d.start == 0 and d.shape == () and d.dtype == np.int64
    d.seed(3)
    a = [d.sample() for _ in range(20)]
    d.seed(3)
    assert a == [d.sample() for _ in range(20)]
    assert all(d.contains(x) for x in a)
    assert not d.contains(4) and not d.contains(-1) and not d.contains(1.0) and not d.contains(True)
    assert np.int32(2) in d
    assert d.sample(mask=np.array([0, 0, 1, 0], dtype=np.int8)) == 2


def test_discrete_rejects_bad_n():
    with pytest.raises(ValueError, match="n must be an int >= 1"):
        satsim.Discrete(0)


def test_box_fields_sample_contains():
    b = satsim.Box(low=0.0, high=1.0, shape=(3,), dtype=np.float32, seed=1)
    assert b.shape == (3,) and b.dtype == np.float32
    assert b.low.shape == (3,) and b.high.tolist() == [1.0, 1.0, 1.0]
    x = b.sample()
    assert x.dtype == np.float32 and b.contains(x)
    assert not b.contains(np.array([2.0, 0, 0], dtype=np.float32))
    u = satsim.Box(low=-np.inf, high=np.inf, shape=(2,))
    assert not u.is_bounded() and u.sample().shape == (2,)
    with pytest.raises(ValueError):
        satsim.Box(low=1.0, high=0.0, shape=(1,))
