"""aif._gymlike: the spaces and Env base aif.gym uses without gymnasium follow Gymnasium's rules
(dtype checked in contains, Dict keys sorted, sampling within the bounds, keyword-only seed)."""

import numpy as np
import pytest

from aif import _gymlike as g
from aif.gym import CollectReturnEnv


def test_box_contains_checks_dtype_shape_and_bounds():
    b = g.Box(0.0, 1.0, (2,), dtype=np.float32)
    assert b.dtype == np.float32 and b.low.dtype == np.float32
    assert b.contains(np.array([0.5, 1.0], dtype=np.float32))
    assert not b.contains(np.array([0.5, 1.0], dtype=np.float64))  # float64 -> float32 loses
    assert not b.contains(np.array([0.5, 1.5], dtype=np.float32))
    assert not b.contains(np.array([0.5], dtype=np.float32))
    assert [0.5, 0.5] in b  # not an array: cast to the box's dtype first, as Gymnasium does
    d = g.Box(-1.0, 1.0, (2,), dtype=np.float64)
    assert d.contains(np.array([0.5, 0.0], dtype=np.float32))  # float32 -> float64 is safe
    assert d.contains(np.array([1, 0]))                         # int64 -> float64 too
    i = g.Box(0, 3, (2,), dtype=np.int8)
    assert i.contains(np.array([0, 3], dtype=np.int8))
    assert not i.contains(np.array([0.0, 3.0]))
    assert not i.contains(np.array([0, 3], dtype=np.int64))
    assert g.Box(0.0, 1.0).dtype == np.float32  # Gymnasium's default dtype
    with pytest.raises(ValueError):
        g.Box([0.0, 0.0, 0.0], 1.0, (2,))
    with pytest.raises(ValueError):
        g.Box(1.0, 0.0, (2,))


def test_discrete_contains_integers_only():
    d = g.Discrete(9)
    for x in (0, 8, np.int64(3), np.int8(2), np.array(4)):
        assert d.contains(x), x
    for x in (9, -1, 3.0, np.float64(3), np.array([3]), "3", None):
        assert not d.contains(x), x
    s = g.Discrete(3, start=-1)
    assert s.contains(-1) and s.contains(1) and not s.contains(2)
    assert isinstance(d.sample(), np.int64)


def test_dict_keys_sorted():
    d = g.Dict({"velocities": g.Box(0, 1), "goal": g.Discrete(2), "alpha": g.MultiBinary(1)})
    assert list(d.keys()) == ["alpha", "goal", "velocities"]
    assert list(d.sample().keys()) == ["alpha", "goal", "velocities"]
    assert d.sample() in d
    assert not d.contains({"alpha": np.array([1], np.int8), "goal": 1})  # a key missing
    env = CollectReturnEnv()
    keys = list(env.observation_space.keys())
    assert keys == sorted(keys)
    obs, _ = env.reset(seed=0)
    assert list(obs.keys()) == keys


def test_box_sampling_stays_within_the_bounds():
    inf = np.inf
    b = g.Box(np.array([5.0, -inf, -inf, 2.0]), np.array([inf, -3.0, inf, 3.0]), dtype=np.float64,
              seed=1)
    s = np.array([b.sample() for _ in range(2000)])
    assert s.dtype == np.float64 and s.shape == (2000, 4)
    assert np.all(s[:, 0] >= 5.0) and np.all(s[:, 1] <= -3.0)
    assert np.all(np.isfinite(s[:, 2]))
    assert np.all((s[:, 3] >= 2.0) & (s[:, 3] <= 3.0))
    assert all(x in b for x in s)
    i = g.Box(0, 3, (1000,), dtype=np.int64, seed=2)
    x = i.sample()
    assert x.dtype == np.int64 and set(np.unique(x)) == {0, 1, 2, 3}
    with pytest.raises(ValueError):
        b.sample(mask=np.ones(4))


def test_seeding_repeats():
    a, b = g.Box(0.0, 1.0, (3,), seed=7), g.Box(0.0, 1.0, (3,), seed=7)
    assert np.array_equal(a.sample(), b.sample())
    d1 = g.Dict({"a": g.Discrete(100), "b": g.Box(0, 1, (2,))}, seed=3)
    d2 = g.Dict({"a": g.Discrete(100), "b": g.Box(0, 1, (2,))}, seed=3)
    x, y = d1.sample(), d2.sample()
    assert x["a"] == y["a"] and np.array_equal(x["b"], y["b"])
    m = g.Discrete(4, seed=0)
    assert {int(m.sample(mask=np.array([0, 0, 1, 0], np.int8))) for _ in range(20)} == {2}
    assert m.sample(mask=np.zeros(4, np.int8)) == 0


def test_seed_is_keyword_only():
    env = CollectReturnEnv()
    with pytest.raises(TypeError):
        env.reset(3)
    obs, info = env.reset(seed=3, options={"calibrate": False})
    assert info["seed"] == 3
    with pytest.raises(TypeError):
        g.Env().reset(3)
