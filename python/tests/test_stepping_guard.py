"""One episode is driven by one thread at a time. Episode.run() releases the GIL, so another
thread could otherwise step the same episode, add a voice or read its summary mid-step; and a
voice could step its own episode from inside the step. Those calls raise RuntimeError."""

import threading

import pytest

import aif


def test_calls_from_another_thread_while_run_steps_raise():
    ep = aif.Episode(aif.Config().set("task.max_steps", 300), aif.Scene.default(), 3)
    inside, release = threading.Event(), threading.Event()

    def hold(rollout, belief):
        # Parks the stepping thread inside a step (waiting releases the GIL).
        inside.set()
        release.wait(30)
        return 0.0

    ep.planner.add_voice("hold", 1.0, hold)
    errors = []

    def drive():
        try:
            ep.run()
        except BaseException as e:  # reported below, in the test's thread
            errors.append(e)

    runner = threading.Thread(target=drive)
    runner.start()
    try:
        assert inside.wait(30), "the episode never planned"
        for call in [ep.step, lambda: ep.step_with(0.5, 0.0), lambda: ep.step_primitive("forward"),
                     ep.run, ep.calibrate, ep.summary, lambda: ep.reason, lambda: ep.done,
                     lambda: ep.goal, lambda: ep.plant_params, ep.current_rays,
                     lambda: ep.planner.add_voice("late", 1.0, lambda r, b: 0.0)]:
            with pytest.raises(RuntimeError, match="the episode is stepping"):
                call()
        assert "stepping" in repr(ep)  # repr does not raise
    finally:
        release.set()  # from now on the voice returns at once
        runner.join(60)
    assert not runner.is_alive() and errors == []
    assert ep.done and ep.reason in ("success", "step_cap")
    assert "late" not in ep.planner.voice_names
    ep.summary()  # between steps, fine again


def test_a_voice_cannot_step_its_own_episode():
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    seen = {}

    def reenter(rollout, belief):
        seen["has_object"] = ep.has_object  # reading from inside the step is fine
        seen["summary"] = ep.summary()["steps"]
        ep.step()
        return 0.0

    ep.planner.add_voice("reenter", 1.0, reenter)
    with pytest.raises(RuntimeError, match=r"aif\.Episode\.step: the episode is stepping"):
        for _ in range(200):
            ep.step()
    assert seen["has_object"] is False and seen["summary"] >= 0
    assert ep.done and ep.reason.startswith("error: RuntimeError: aif.Episode.step: the episode is")
