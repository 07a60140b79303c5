"""Adding a voice changes the shape of the planner's scores. Views of the old scores must not
read freed memory: they keep showing the old scores, and new views have the new shape."""

import numpy as np

import aif


def test_old_score_views_stay_valid_after_add_voice(planned_step):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.calibrate()
    planned_step(ep)
    p = ep.planner
    evaluation = p.last_evaluation
    old = [p.raw_scores, p.weighted_scores, p.total_scores, evaluation.raw, evaluation.total]
    snapshots = [v.copy() for v in old]
    assert old[0].shape == (9, 5)

    p.add_voice("zero", 1.0, lambda rollout, belief: 0.0)
    assert p.raw_scores.shape == (0, 0)  # no evaluation with the new voice yet
    planned_step(ep)
    for _ in range(10):
        ep.step()
    for v, s in zip(old, snapshots):
        assert np.array_equal(v, s)  # frozen, and still the memory they were taken from
    assert p.raw_scores.shape == (9, 6) and evaluation.raw.shape == (9, 6)
    assert np.all(p.raw_scores[:, 5] == 0.0)
    assert ep._address("raw_scores") == p.raw_scores.__array_interface__["data"][0]
