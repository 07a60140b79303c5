"""aif.Renderer: frames of the offscreen renderer of `aif render` (EGL; skipped where there is
no offscreen OpenGL, and without AIF_BUILD_RENDER)."""

import gc

import numpy as np
import pytest

import aif

pytestmark = pytest.mark.skipif(not hasattr(aif, "Renderer"),
                                reason="built without the renderer (AIF_BUILD_RENDER=OFF)")


@pytest.fixture(scope="module")
def egl():
    try:
        r = aif.Renderer(aif.Episode(seed=0), width=64, height=64)
    except RuntimeError as e:
        pytest.skip(f"no offscreen OpenGL (EGL) here: {e}")
    return r.description


def test_frames_follow_the_episode(egl):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed=3)
    r = aif.Renderer(ep, width=160, height=120, camera="top")
    first = r.render()
    assert first.shape == (120, 160, 3) and first.dtype == np.uint8
    assert first.flags.writeable and first.std() > 10  # a picture, not a blank frame
    assert np.array_equal(r.render(), first)  # nothing stepped: the same frame
    for _ in range(40):
        r.record(ep.step())
    later = r.render()
    assert not np.array_equal(later, first)
    assert r.width == 160 and r.height == 120 and r.episode is ep
    # reset follows another episode, of another scene too.
    other = aif.Episode(aif.Config(), aif.Scene.random(5), seed=1)
    r.reset(other)
    assert r.episode is other and not np.array_equal(r.render(), first)


def test_renderers_share_one_context(egl):
    """Several renderers at once; collecting one leaves the others working."""
    ep = aif.Episode(seed=1)
    a = aif.Renderer(ep, width=64, height=64, panel=True)
    b = aif.Renderer(ep, width=80, height=64)
    fa, fb = a.render(), b.render()
    del a
    gc.collect()
    assert np.array_equal(b.render(), fb)
    c = aif.Renderer(ep, width=64, height=64, panel=True)
    assert np.array_equal(c.render(), fa)


def test_bad_arguments(egl):
    ep = aif.Episode(seed=0)
    for kwargs, match in [({"width": 10}, "width 10"), ({"height": 5000}, "height 5000"),
                          ({"camera": "side"}, "camera"), ({"overlays": "rays,ghosts"}, "overlays"),
                          ({"map": "heat"}, "map"), ({"samples": 9}, "samples")]:
        with pytest.raises(ValueError, match=match):
            aif.Renderer(ep, **kwargs)
    with pytest.raises(TypeError, match="expected an aif.Episode"):
        aif.Renderer("episode")
    r = aif.Renderer(ep, width=64, height=64)
    with pytest.raises(TypeError):
        r.reset(None)
