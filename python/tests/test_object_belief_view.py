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


def test_a_scene_prior_is_the_belief_at_the_start():
    # The default room with twice the weight in a 2 m square at its far corner: cells there
    # start at 2 / (N + n) and the rest at 1 / (N + n), n the cells whose centres the square holds.
    text = aif.Scene.default().to_yaml() + (
        "object_prior:\n  background: 1\n  regions:\n"
        "    - {center: [5.0, 5.0], size: [2.0, 2.0], weight: 1}\n")
    scene = aif.Scene.from_yaml(text, "prior.yaml")
    assert scene.object_prior == {
        "background": 1.0,
        "regions": [{"center": [5.0, 5.0], "size": [2.0, 2.0], "weight": 1.0, "yaw_deg": 0.0}]}
    assert aif.Scene.default().object_prior is None
    ep = aif.Episode(aif.Config().set("task.object_known", False), scene, 3)
    b = ep.object_belief
    n_all = b.size
    inside = 24 * 24  # the 2 m square over cells of 1/12 m: 24 x 24 centres
    low, high = 1.0 / (n_all + inside), 2.0 / (n_all + inside)
    assert math.isclose(b[0, 0], low) and math.isclose(b[-1, -1], high)
    assert int(np.isclose(b, high).sum()) == inside
    assert math.isclose(ep.object_entropy, entropy_bits(np.asarray(b)))
