"""A Python voice's score must be a finite float: a NaN would win the planner's argmin (every
comparison with it is false) and None or a string would surface as an anonymous cast error.
Either is refused with an error that names the voice and the primitive."""

import math

import pytest

import aif


def episode_with_voice(fn):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.calibrate()
    ep.planner.add_voice("odd", 1.0, fn)
    return ep


def step_expecting_an_error(ep, limit=200):
    for _ in range(limit):
        ep.step()
    raise AssertionError("no error raised")


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_non_finite_score_is_a_value_error(bad):
    # Only candidate 0 (forward) is non-finite: the case argmin with `<` gets wrong.
    ep = episode_with_voice(lambda rollout, belief: bad if rollout.primitive == 0 else 1.0)
    with pytest.raises(ValueError, match=r'voice "odd" returned .* for primitive "forward"; '
                                         r"expected a finite float"):
        step_expecting_an_error(ep)
    assert ep.done and ep.reason.startswith('error: voice "odd" returned')


@pytest.mark.parametrize("bad", [None, "0.5", [1.0]])
def test_non_number_score_is_a_type_error(bad):
    ep = episode_with_voice(lambda rollout, belief: bad)
    with pytest.raises(TypeError, match=r'voice "odd" returned .* for primitive "forward"; '
                                        r"expected a float"):
        step_expecting_an_error(ep)
    assert ep.done and ep.reason.startswith("error: voice")


def test_numbers_that_are_not_floats_are_fine():
    ep = episode_with_voice(lambda rollout, belief: rollout.primitive)  # an int
    for _ in range(50):
        ep.step()
    assert not ep.done and ep.reason == "running"
