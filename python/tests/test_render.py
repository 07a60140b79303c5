"""aif.Renderer and render_mode="rgb_array": frames of the offscreen renderer of `aif render`
(EGL; skipped where there is no offscreen OpenGL, and without AIF_BUILD_RENDER)."""

import gc
import os
import subprocess

import numpy as np
import pytest

import aif
from aif.gym import CollectReturnEnv

pytestmark = pytest.mark.skipif(not hasattr(aif, "Renderer"),
                                reason="built without the renderer (AIF_BUILD_RENDER=OFF)")


@pytest.fixture(scope="module")
def egl():
    try:
        r = aif.Renderer(aif.Episode(seed=0), width=64, height=64)
    except RuntimeError as e:
        pytest.skip(f"no offscreen OpenGL (EGL) here: {e}")
    return r.description


def read_png(path):
    """An 8-bit RGB PNG as an (h, w, 3) array, without Pillow: zlib and the five filters."""
    import struct
    import zlib

    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 2, "expected 8-bit RGB"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    stride = width * 3
    out = np.zeros((height, stride), dtype=np.int32)
    prev = np.zeros(stride, dtype=np.int32)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = np.frombuffer(raw, np.uint8, stride, y * (stride + 1) + 1).astype(np.int32)
        cur = np.zeros(stride, dtype=np.int32)
        for x in range(stride):
            a = cur[x - 3] if x >= 3 else 0
            b = prev[x]
            c = prev[x - 3] if x >= 3 else 0
            if f == 0:
                p = 0
            elif f == 1:
                p = a
            elif f == 2:
                p = b
            elif f == 3:
                p = (a + b) // 2
            else:
                pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            cur[x] = (line[x] + p) & 0xFF
        out[y] = cur
        prev = cur
    return out.reshape(height, width, 3).astype(np.uint8)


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


def test_same_frame_as_aif_render(egl, aif_cli, tmp_path):
    """Frame 0 of `aif render` and the env's first frame: the same renderer, the same pixels."""
    out = tmp_path / "frames"
    subprocess.run([aif_cli, "render", "--seed", "3", "--frames", "1", "--no-panel", "--width", "96",
                    "--height", "64", "--frames-dir", str(out), "--quiet"], check=True)
    cli = read_png(out / "frame_00000.png")
    env = CollectReturnEnv(render_mode="rgb_array", render_size=(96, 64))
    env.reset(seed=3)
    frame = env.render()
    assert frame.shape == cli.shape
    assert np.array_equal(frame, cli)


def test_env_rgb_array(egl):
    env = CollectReturnEnv(render_mode="rgb_array", render_size=(128, 96), render_panel=True,
                           max_steps=30)
    assert env.metadata["render_modes"] == ["rgb_array"] and env.metadata["render_fps"] == 30
    with pytest.raises(RuntimeError):
        env.render()  # before reset
    env.reset(seed=2)
    frames = [env.render()]
    for _ in range(30):
        *_, terminated, truncated, _info = env.step(0)
        frames.append(env.render())
        if terminated or truncated:
            break
    assert all(f.shape == (96, 128, 3) and f.dtype == np.uint8 for f in frames)
    assert not np.array_equal(frames[0], frames[-1])
    env.reset(seed=2)  # the same renderer, a new episode: the first frame again
    assert np.array_equal(env.render(), frames[0])
    assert CollectReturnEnv().render() is None  # no render_mode: nothing
    with pytest.raises(ValueError, match="render_mode"):
        CollectReturnEnv(render_mode="human")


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


def test_object_belief_map(egl):
    # The object search's belief on the floor: where it is largest (the room not yet seen) the
    # floor turns magenta. With the object's place given there is no belief: ValueError.
    ep = aif.Episode(aif.Config().set("task.object_known", False), seed=3)
    for _ in range(20):
        ep.step()
    plain = aif.Renderer(ep, width=160, height=120, camera="top", overlays="none").render()
    shaded = aif.Renderer(ep, width=160, height=120, camera="top", overlays="none",
                          map="object").render()
    r, g, b = (shaded[..., k].astype(int) for k in range(3))
    magenta = (r > g + 60) & (b > g + 30)
    assert magenta.sum() > 2000
    r, g, b = (plain[..., k].astype(int) for k in range(3))
    assert ((r > g + 60) & (b > g + 30)).sum() < 50
    with pytest.raises(ValueError, match="task.object_known: false"):
        aif.Renderer(aif.Episode(seed=3), map="object")
