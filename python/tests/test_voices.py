"""Voices from Python: a voice written in Python takes part in the sum, built-in voices can be
reweighted and switched off, and the scores reach the candidate log."""

import csv
import io

import numpy as np
import pytest

import aif


def make_episode(seed=3, **config):
    c = aif.Config()
    for k, v in config.items():
        c.set(k, v)
    ep = aif.Episode(c, aif.Scene.default(), seed)
    ep.calibrate()
    return ep


def test_huge_weight_voice_decides_the_primitive(planned_step):
    baseline = planned_step(make_episode()).policy
    target = "pivot_left" if baseline != "pivot_left" else "pivot_right"

    ep = make_episode()
    calls = []

    def prefer_target(rollout, belief):
        calls.append(rollout.name)
        return 0.0 if rollout.name == target else 1.0

    voice = ep.planner.add_voice("prefer_target", 1e6, prefer_target)
    assert voice.is_python and voice.weight == 1e6 and voice.fn is prefer_target
    assert ep.planner.voice_names[-1] == "prefer_target"
    rec = planned_step(ep)
    assert rec.policy == target != baseline
    assert calls[:9] == ep.planner.primitive_names  # once per candidate, in library order
    raw = ep.planner.raw_scores
    assert raw.shape == (9, 6)
    assert list(raw[:, 5]) == [0.0 if n == target else 1.0 for n in ep.planner.primitive_names]
    assert rec.voice_terms[5] == 0.0 and len(rec.voice_terms) == 6
    # Every later planned choice follows it too (commitment switches to a better one at once).
    for _ in range(100):
        r = ep.step()
        if r.planned:
            assert r.policy == target

    # Switched off, it no longer counts.
    ep.planner.voice("prefer_target").enabled = False
    planned_step(ep)
    assert np.all(ep.planner.raw_scores[:, 5] == 0.0)


def test_python_voice_sees_rollouts_and_belief(planned_step):
    ep = make_episode()
    seen = {}
    commands = {name: (v, w) for name, v, w in ep.planner.primitives}

    def probe(rollout, belief, context):
        assert rollout.states.shape == (5, 5) and rollout.poses.shape == (5, 3)
        assert np.shares_memory(rollout.states, rollout.poses)
        assert tuple(rollout.command) == commands[rollout.name]
        assert belief.occupancy.shape == (belief.ny, belief.nx)
        assert len(context.goal) == 2 and context.rays.shape == (17,)
        seen[rollout.name] = rollout.states.copy()
        return 0.0

    ep.planner.add_voice("probe", 1.0, probe)
    planned_step(ep)
    assert sorted(seen) == sorted(commands)
    for k, name in enumerate(ep.planner.primitive_names):
        assert np.array_equal(seen[name], ep.planner.rollouts[k])


def test_voice_object_with_prepare(planned_step):
    ep = make_episode()

    class Counting:
        def __init__(self):
            self.prepared = self.scored = 0

        def prepare(self, belief, context):
            self.prepared += 1

        def __call__(self, rollout, belief):
            self.scored += 1
            return 0.0

    v = Counting()
    ep.planner.add_voice("counting", 1.0, v)
    planned_step(ep)
    assert v.prepared >= 1 and v.scored == 9 * v.prepared


def test_reweighting_from_python_equals_config():
    a = make_episode(seed=6, **{"voices.memory.weight": 0.1, "voices.epistemic.enabled": False})
    b = make_episode(seed=6)
    b.planner.voice("memory").weight = 0.1
    b.planner.voice("epistemic").enabled = False
    a.run()
    b.run()
    strip = lambda s: {k: v for k, v in s.items() if k not in ("wall_time_s", "steps_per_second")}
    assert strip(a.summary()) == strip(b.summary())
    assert np.all(b.planner.weighted_scores[:, 2] == 0.0)


def test_python_voice_in_candidate_log(tmp_path):
    c = aif.Config().set("task.max_steps", 60)
    ep = aif.Episode(c, aif.Scene.default(), 3, log=True, log_candidates=True)
    ep.planner.add_voice("wall", 2.0, lambda r, b: float(r.poses[-1, 0]))
    ep.run()
    ep.write_outputs(str(tmp_path))
    rows = list(csv.DictReader(io.StringIO((tmp_path / "candidates.csv").read_text())))
    assert rows and "raw_wall" in rows[0] and "J_wall" in rows[0]
    for row in rows:
        assert float(row["J_wall"]) == pytest.approx(2.0 * float(row["raw_wall"]))
    steps = (tmp_path / "steps.csv").read_text().splitlines()
    assert steps[0].endswith(",J_wall")


def test_voice_errors(planned_step):
    ep = make_episode()
    with pytest.raises(ValueError, match="exists"):
        ep.planner.add_voice("goal", 1.0, lambda r, b: 0.0)
    with pytest.raises(ValueError):
        ep.planner.add_voice("a,b", 1.0, lambda r, b: 0.0)
    with pytest.raises(TypeError):
        ep.planner.add_voice("x", 1.0, 42)
    with pytest.raises(KeyError):
        ep.planner.voice("nobody")

    def broken(rollout, belief):
        raise RuntimeError("boom")

    ep.planner.add_voice("broken", 1.0, broken)
    with pytest.raises(RuntimeError, match="boom"):
        planned_step(ep)
    # The failed step had already fed the belief without counting itself: the episode ends
    # there, and stepping on raises rather than apply that step a second time.
    assert ep.done and not ep.success
    assert ep.reason == "error: RuntimeError: boom"
    assert ep.summary()["reason"] == "error: RuntimeError: boom"
    steps, visits, uncertainty = ep.steps, ep.visits.copy(), ep.uncertainty.copy()
    ep.planner.voice("broken").enabled = False  # even once the voice would work
    for call in (ep.step, lambda: ep.step_with(0.5, 0.0), lambda: ep.step_primitive("forward"), ep.run):
        with pytest.raises(RuntimeError, match=r"the episode has ended \(error: RuntimeError: boom\)"):
            call()
    assert ep.steps == steps
    assert np.array_equal(ep.visits, visits) and np.array_equal(ep.uncertainty, uncertainty)


def test_a_python_voice_may_veto(planned_step):
    """An object with vetoes(score) vetoes candidates like the safety voice does; the evaluation
    says which, and a vetoed committed primitive is dropped (commitment reason "unsafe")."""
    ep = make_episode(**{"commitment.margin": 100.0})  # only a veto (or expiry) ends a commitment
    first = planned_step(ep)

    class Ban:
        def __call__(self, rollout, belief):
            return 1.0 if rollout.name == first.policy else 0.0

        def vetoes(self, score):
            return score == 1.0

    # A banned candidate is never the best, so the veto has somewhere to go.
    ep.planner.add_voice("ban", 1e6, Ban())
    assert ep.planner.voice("ban").vetoes(1.0) and not ep.planner.voice("ban").vetoes(0.0)
    for _ in range(50):
        rec = ep.step()
        if rec.planned:
            break
    vetoed = ep.planner.last_evaluation.vetoed
    assert vetoed == [n == first.policy for n in ep.planner.primitive_names]
    assert rec.policy != first.policy
    assert rec.commitment in ("unsafe", "new")  # "new" only if the commitment had run out


def test_the_safety_voice_vetoes_above_unsafe_safety():
    ep = make_episode(**{"commitment.unsafe_safety": 2.5})
    safety = ep.planner.voice("safety")
    assert not safety.vetoes(2.5) and safety.vetoes(2.6) and safety.vetoes(float("nan"))
    assert not ep.planner.voice("goal").vetoes(1e9)


def test_planner_voices_lists_the_voices_in_use():
    c = aif.Config()
    assert c.get("planner.voices") == ["goal", "safety", "epistemic", "efficiency", "memory"]
    ep = aif.Episode(c.set("planner.voices", ["memory", "goal", "clearance"]), aif.Scene.default(), 1)
    assert ep.planner.voice_names == ["memory", "goal", "clearance"]
    assert c.to_dict()["planner"]["voices"] == ["memory", "goal", "clearance"]
    with pytest.raises(ValueError, match=r'planner.voices: unknown voice "foo" \(known: goal, '):
        aif.Episode(aif.Config().set("planner.voices", ["goal", "foo"]), aif.Scene.default(), 1)
    with pytest.raises(ValueError, match=r'planner.voices: voice "goal" listed twice'):
        aif.Episode(aif.Config().set("planner.voices", ["goal", "goal"]), aif.Scene.default(), 1)
