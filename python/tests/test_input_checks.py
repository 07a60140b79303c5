"""Python takes what the config and the command line take, and says so when it does not: no NaN
commands, voice weights in the config's range, voice scores the planner can sum, outputs
written whole or not at all, and no call that silently does nothing (calibrating late,
stepping an episode that is over)."""

import math
import os

import pytest

import aif


def fresh(max_steps=None, **kwargs):
    cfg = aif.Config()
    if max_steps is not None:
        cfg.set("task.max_steps", max_steps)
    return aif.Episode(cfg, aif.Scene.default(), 3, **kwargs)


@pytest.mark.parametrize("v, omega", [(math.nan, math.nan), (math.nan, 0.0), (0.3, math.inf),
                                      (-math.inf, 0.0)])
def test_step_with_refuses_non_finite_commands(v, omega):
    ep = fresh()
    ep.step_with(0.3, 0.0)
    before = ep.plant_state.copy()
    with pytest.raises(ValueError, match=r"Episode\.step_with: (v|omega): expected a finite number, got"):
        ep.step_with(v, omega)
    # Refused before the step: the episode goes on where it was.
    assert not ep.done and ep.steps == 1 and ep.reason == "running"
    assert (ep.plant_state == before).all()
    ep.step_with(0.3, 0.0)
    assert ep.steps == 2


@pytest.mark.parametrize("bad", [math.nan, -1.0, 101.0, math.inf])
def test_a_built_in_voice_weight_takes_the_config_range(bad):
    ep = fresh()
    voice = ep.planner.voice("goal")
    with pytest.raises(ValueError, match=r"^voices\.goal\.weight: expected a (finite )?number in \[0, 100\]"):
        voice.weight = bad
    assert voice.weight == 2.2  # unchanged
    voice.weight = 100.0  # the range's own ends are fine
    voice.weight = 0.0
    # The same message as the config's own check.
    with pytest.raises(ValueError, match=r"voices\.goal\.weight: expected a number in \[0, 100\]"):
        aif.Config().set("voices.goal.weight", -1.0)


@pytest.mark.parametrize("bad", [math.nan, -0.5, -math.inf, math.inf])
def test_a_python_voice_weight_is_finite_and_not_negative(bad):
    ep = fresh()
    with pytest.raises(ValueError, match=r"add_voice: voices\.mine\.weight: expected a (finite )?number >= 0"):
        ep.planner.add_voice("mine", bad, lambda r, b: 0.0)
    assert "mine" not in ep.planner.voice_names
    voice = ep.planner.add_voice("mine", 1e6, lambda r, b: 0.0)  # a scale of its own: no upper bound
    with pytest.raises(ValueError, match=r"voices\.mine\.weight: expected"):
        voice.weight = bad
    assert voice.weight == 1e6


@pytest.mark.parametrize("score", [1e308, -1e308, 1e301])
def test_a_python_voice_score_too_large_to_sum_is_an_error(score):
    ep = fresh()
    ep.planner.add_voice("huge", 2.0, lambda r, b: score)
    with pytest.raises(ValueError, match=r'voice "huge" returned .* for primitive "\w+"; expected a float of '
                                         r"magnitude at most 1e\+300"):
        for _ in range(200):
            ep.step()
    assert ep.done and ep.reason.startswith('error: voice "huge"')


def test_a_sum_that_still_overflows_is_an_error_naming_the_voice():
    ep = fresh()
    ep.planner.add_voice("big", 1e10, lambda r, b: 1e300)  # each allowed, the product is not
    with pytest.raises(OverflowError, match=r'voice "big": score 1e\+300 for primitive "\w+", times its '
                                            r"weight 1e\+10, overflows the total J to inf"):
        for _ in range(200):
            ep.step()
    assert ep.done


def test_calibrate_once_before_the_first_step():
    ep = fresh()
    ep.calibrate()
    with pytest.raises(RuntimeError, match=r"aif\.Episode\.calibrate: the episode is calibrated already"):
        ep.calibrate()
    late = fresh()
    late.step()
    with pytest.raises(RuntimeError, match=r"aif\.Episode\.calibrate: the episode has taken 1 steps; "
                                           r"calibrate before the first step"):
        late.calibrate()


def test_stepping_an_episode_that_is_over_raises():
    ep = fresh(max_steps=3)
    ep.run()
    assert ep.done and ep.reason == "step_cap" and ep.steps == 3
    for call in (ep.step, lambda: ep.step_with(0.5, 0.0), lambda: ep.step_primitive("forward"),
                 ep.run, ep.calibrate):
        with pytest.raises(RuntimeError, match=r"the episode has ended \(step_cap\) after 3 steps; "
                                               r"make a new aif\.Episode"):
            call()
    assert ep.steps == 3


def test_write_outputs_without_a_log_writes_nothing(tmp_path):
    ep = fresh(max_steps=5)
    ep.run()
    out = tmp_path / "out"
    with pytest.raises(RuntimeError, match=r"write_outputs: the episode was made without a log"):
        ep.write_outputs(str(out))
    assert not out.exists() and os.listdir(tmp_path) == []


def test_write_outputs_is_all_or_nothing(tmp_path):
    out = tmp_path / "out"
    first = fresh(max_steps=5, log=True, log_candidates=True)
    first.run()
    first.write_outputs(str(out))
    assert (out / "candidates.csv").exists()
    # A second episode into the same folder replaces the first one's files whole.
    second = fresh(max_steps=4, log=True)
    second.run()
    second.write_outputs(str(out))
    assert sorted(os.listdir(out)) == ["config.yaml", "map.pgm", "map.yaml", "scene.yaml", "steps.csv",
                                       "summary.json", "topdown.png", "topdown.svg", "uncertainty.pgm",
                                       "visits.pgm"]
    assert os.listdir(tmp_path) == ["out"]  # nothing left beside it
    # A folder holding anything else is refused and left as it was.
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep")
    with pytest.raises(ValueError, match=r"write_outputs .*mine: holds notes.txt, which is not a file aif run"):
        second.write_outputs(str(mine))
    assert os.listdir(mine) == ["notes.txt"]
    assert sorted(os.listdir(tmp_path)) == ["mine", "out"]
