"""Episode.object_belief: the belief over the object's place (task.object_known false) as a
read-only NumPy view of the C++ grid, shaped like the other maps; None with the place given."""

import gc
import math
import weakref

import numpy as np
import pytest

import aif


def search_episode(seed=3):
    ep = aif.Episode(aif.Config().set("task.object_known", False), aif.Scene.default(), seed)
    ep.calibrate()
    return ep


def address(a):
    return a.__array_interface__["data"][0]


def entropy_bits(p):
    p = p[p > 0.0]
    return float(-(p * np.log2(p)).sum())


def test_none_when_the_place_is_given(episode):
    assert episode.object_belief is None
    assert episode.object_entropy == 0.0
    with pytest.raises(KeyError):
        episode._address("object_belief")


def test_a_read_only_view_of_the_cpp_grid_shaped_like_the_maps():
    ep = search_episode()
    b = ep.object_belief
    assert b.shape == ep.occupancy.shape == (ep.belief.ny, ep.belief.nx)
    assert b.dtype == np.float64 and b.strides == ep.occupancy.strides
    assert not b.flags.writeable and not b.flags.owndata
    assert address(b) == ep._address("object_belief")  # no copy
    assert b.base is ep  # the view keeps its episode alive
    assert np.shares_memory(b, ep.object_belief)  # a second read is the same memory
    with pytest.raises(ValueError):
        b[0, 0] = 1.0
    # The uniform prior: 1 / N everywhere, log2 N bits.
    n = b.size
    assert np.allclose(b, 1.0 / n) and math.isclose(b.sum(), 1.0)
    assert math.isclose(ep.object_entropy, math.log2(n))


def test_changes_in_place_and_equals_the_cpp_belief():
    ep = search_episode()
    b = ep.object_belief
    for _ in range(30):
        rec = ep.step()
        # A probability distribution after every step, whose entropy is the one the C++ side
        # computed (steps.csv's object_entropy), read through the view taken before the steps.
        assert math.isclose(b.sum(), 1.0, rel_tol=0, abs_tol=1e-9)
        assert b.min() >= 0.0
        assert math.isclose(entropy_bits(b), rec.object_entropy, rel_tol=0, abs_tol=1e-9)
        assert rec.object_entropy == ep.object_entropy
    assert address(b) == ep._address("object_belief")  # never reallocated
    # The robot looked ahead: part of the room is now less likely than the prior, and the cells
    # under the robot (the body would have pushed the object away) are among them.
    assert b.min() < 1.0 / b.size < b.max()
    x, y = ep.plant_state[0], ep.plant_state[1]
    i, j = ep.belief.cell(x, y)
    assert b[j, i] < 1.0 / b.size


def test_view_outlives_its_name_but_not_its_memory():
    ep = search_episode()
    ep.step()
    b = ep.object_belief
    snapshot = b.copy()
    alive = weakref.ref(ep)
    del ep
    gc.collect()
    assert alive() is not None and np.array_equal(b, snapshot)
    del b
    gc.collect()
    assert alive() is None
