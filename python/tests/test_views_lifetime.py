"""Views of the episode's memory keep the episode alive, and only as long as they live."""

import gc
import weakref

import numpy as np

import aif


def test_views_keep_the_episode_alive():
    # A local episode: a pytest fixture would keep it alive by itself.
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.step()
    views = [ep.occupancy, ep.visits, ep.plant_state, ep.rays, ep.belief.uncertainty,
             ep.planner.raw_scores]
    snapshots = [v.copy() for v in views]
    alive = weakref.ref(ep)
    del ep
    gc.collect()
    assert alive() is not None
    for v, s in zip(views, snapshots):
        assert np.array_equal(v, s)
    del views, v
    gc.collect()
    assert alive() is None
