"""Hostile and clumsy values from Python, by class, each class with one mechanism: numbers the
C++ side cannot take (seeds past 64 bits, actions past the space, weights that are not finite)
are refused with ValueError naming the argument; text with a control character is refused
whole, never cut at a NUL; a batch too large for the machine is refused before it allocates;
a voice is not changed from another thread while its planner steps."""

import math
import os
import threading

import numpy as np
import pytest

import aif
import aif.gym
from aif.vector import CollectReturnVectorEnv

BAD_SEEDS = [2**64, 2**64 + 5, 2**200, -1, -(2**63)]


@pytest.mark.parametrize("seed", BAD_SEEDS)
def test_seeds_outside_64_bits_are_value_errors(seed):
    env = aif.gym.CollectReturnEnv()
    for call, what in ((lambda: env.reset(seed=seed), "reset: seed"),
                       (lambda: aif.Episode(seed=seed), "Episode: seed"),
                       (lambda: aif.EpisodeBatch(seeds=[0, seed]), r"EpisodeBatch: seeds\[1\]"),
                       (lambda: CollectReturnVectorEnv(2).reset(seed=[0, seed]), r"seeds\[1\]")):
        with pytest.raises(ValueError, match=what + r": expected an integer in \[0, 2\*\*64 - 1\]"):
            call()


@pytest.mark.parametrize("seed", [0, 2**63, 2**64 - 1, np.uint64(2**64 - 1), np.int8(3)])
def test_every_64_bit_seed_is_taken(seed):
    obs, info = aif.gym.CollectReturnEnv().reset(seed=seed)
    assert info["seed"] == int(seed)
    assert aif.Episode(seed=seed).summary()["seed"] == int(seed)


@pytest.mark.parametrize("seed", [1.5, "3", True, None])
def test_seeds_that_are_no_integers_are_type_errors(seed):
    with pytest.raises(TypeError, match="expected an integer seed"):
        aif.EpisodeBatch(seeds=[seed])


@pytest.mark.parametrize("action", [2**63, 2**64, -(2**63) - 1, 9, -1, np.uint64(2**63),
                                    np.array(2**40), 1.0, True, "0", None, np.array([1])])
def test_actions_outside_the_space_are_value_errors(action):
    env = aif.gym.CollectReturnEnv()
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"not in Discrete\(9\)"):
        env.step(action)
    assert env.episode.steps == 0  # refused before the step


@pytest.mark.parametrize("weight", [math.nan, math.inf, -math.inf, np.float64("nan")])
@pytest.mark.parametrize("term", ["progress", "pickup", "home", "blocked"])
def test_reward_weights_must_be_finite(term, weight):
    with pytest.raises(ValueError, match=f"reward_weights: {term}: expected a finite number"):
        aif.gym.CollectReturnEnv(reward_weights={term: weight})
    with pytest.raises(ValueError, match=f"{term}: expected a finite number"):
        CollectReturnVectorEnv(2, reward_weights={term: weight})
    with pytest.raises(ValueError, match=f"EpisodeBatch: reward: {term}: expected a finite number"):
        aif.EpisodeBatch(seeds=[0], reward={term: weight})
    with pytest.raises(ValueError, match="expected a finite number"):
        aif.CollectReturnTask({term: weight})


CONTROL = ["\0", "\n", "\r", "\x1b[31m", "\x7f", "\t"]


@pytest.mark.parametrize("bad", CONTROL)
def test_text_with_a_control_character_is_refused_whole(bad, tmp_path):
    calls = [
        ("Config.set: key", lambda t: aif.Config().set(f"voices.goal{t}.weight", 1.0)),
        ("Config.get: key", lambda t: aif.Config().get(f"voices{t}goal")),
        ("Config.set_yaml: assignment", lambda t: aif.Config().set_yaml(f"task.max_steps{t}=3")),
        ("Config.preset: name", lambda t: aif.Config.preset(f"default{t}")),
        ("Config.load: path", lambda t: aif.Config.load(str(tmp_path / f"c{t}.yaml"))),
        ("Scene.load: path", lambda t: aif.Scene.load(str(tmp_path / f"s{t}.yaml"))),
        ("Episode.step_primitive: name", lambda t: aif.Episode().step_primitive(f"forward{t}x")),
        ("Planner.voice: name", lambda t: aif.Episode().planner.voice(f"goal{t}")),
        ("add_voice: name", lambda t: aif.Episode().planner.add_voice(f"v{t}", 1.0, lambda r, b: 0.0)),
    ]
    for what, call in calls:
        with pytest.raises(ValueError) as e:
            call(bad)
        message = str(e.value)
        assert message.startswith(what), message
        assert "\n" not in message and "\0" not in message and "\x1b" not in message
        assert "\\x%02x" % ord(bad[0]) in message  # shown escaped, and the message goes on past it
        assert message.endswith("expected text without control characters (a NUL, a newline, ESC)")


def test_a_nul_in_scene_text_is_refused():
    with pytest.raises(ValueError, match="a NUL character in the text"):
        aif.Scene.from_yaml("width: 6\0\nheight: 6\n")


def test_long_text_is_cut_in_the_message():
    with pytest.raises(ValueError) as e:
        aif.Config().set("x" * 5000 + "\0", 1)
    assert len(str(e.value)) < 200 and '..."' in str(e.value)


@pytest.mark.parametrize("n", [100_000, 10**6])
def test_a_batch_too_large_for_the_machine_is_refused_up_front(n):
    memory = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")
    if n * 400 * 1024 < memory:
        pytest.skip(f"this machine's {memory / 1e9:.0f} GB would hold {n} episodes")
    with pytest.raises(ValueError, match=rf"EpisodeBatch: {n} episodes need about [0-9.]+ GB "
                                         r"\([0-9.]+ KiB each\), more than this machine's [0-9.]+ GB"):
        aif.EpisodeBatch(seeds=range(n))
    with pytest.raises(ValueError, match="episodes need about"):
        CollectReturnVectorEnv(n)


def test_a_batch_that_fits_is_built():
    assert len(aif.EpisodeBatch(seeds=range(4))) == 4


@pytest.mark.parametrize("change", [
    ("Voice.weight", lambda v: setattr(v, "weight", 0.5)),
    ("Voice.enabled", lambda v: setattr(v, "enabled", False)),
])
@pytest.mark.parametrize("voice", ["goal", "safety", "mine"])
def test_a_voice_is_not_changed_from_another_thread_while_its_planner_steps(change, voice):
    what, apply = change
    ep = aif.Episode(seed=1)
    inside, release = threading.Event(), threading.Event()

    def waits(rollout, belief):  # holds the step until the main thread has tried
        inside.set()
        release.wait(10)
        raise RuntimeError("stop")  # ends the episode at once

    ep.planner.add_voice("mine", 0.1, waits)
    v = ep.planner.voice(voice)
    before = (v.weight, v.enabled)
    worker = threading.Thread(target=lambda: pytest.raises(RuntimeError, ep.run))
    worker.start()
    try:
        assert inside.wait(10)
        with pytest.raises(RuntimeError, match=f"aif.{what}: the episode is stepping"):
            apply(v)
        assert (v.weight, v.enabled) == before
    finally:
        release.set()
        worker.join()
    apply(v)  # between steps (here: after the end) it is allowed
