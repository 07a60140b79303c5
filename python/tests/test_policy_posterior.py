"""The policy posterior from Python: q as a read-only view of the planner's memory, the record's
policy_entropy and policy_logq, and softmax selection giving the same episode as `aif run`."""

import csv
import math
import subprocess

import numpy as np
import pytest

import aif


def soft_config(precision=1.0, max_steps=200):
    return (aif.Config().set("planner.selection", "softmax").set("planner.precision", precision)
            .set("task.max_steps", max_steps))


def test_q_is_a_view_that_sums_to_one(planned_step):
    ep = aif.Episode(soft_config(), aif.Scene.default(), 3)
    ep.calibrate()
    rec = planned_step(ep)
    q = ep.planner.policy_posterior
    assert q.shape == (9,)
    assert not q.flags.writeable
    assert math.isclose(float(q.sum()), 1.0, abs_tol=1e-12)
    ev = ep.planner.last_evaluation
    assert np.array_equal(ev.q, q)
    assert rec.policy_logq == ev.log_q[rec.primitive]
    assert rec.policy_entropy == pytest.approx(float(-(q[q > 0] * np.log(q[q > 0])).sum()), abs=1e-12)
    # The view follows the planner in place: the next planned step shows up without a new read.
    before = q.copy()
    planned_step(ep)
    assert np.array_equal(q, ep.planner.last_evaluation.q)
    assert ep.planner.precision == 1.0
    del before


def test_no_precision_no_posterior(planned_step):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    ep.calibrate()
    rec = planned_step(ep)
    assert ep.planner.policy_posterior.shape == (0,)
    assert ep.planner.precision is None
    assert math.isnan(rec.policy_entropy) and math.isnan(rec.policy_logq)
    assert aif.Config().get("planner.precision") is None


def test_softmax_without_precision_is_refused():
    with pytest.raises(ValueError, match="softmax selection needs planner.precision"):
        aif.Episode(aif.Config().set("planner.selection", "softmax"), aif.Scene.default(), 0)
    for bad in (0, -1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="planner.precision"):
            aif.Config().set("planner.precision", bad)


def test_the_same_episode_as_the_command_line(aif_cli, tmp_path):
    out = tmp_path / "run"
    subprocess.run([aif_cli, "run", "--quiet", "--seed", "5", "--max-steps", "200",
                    "--set", "planner.selection=softmax", "--set", "planner.precision=1",
                    "--out", str(out)], check=True)
    with open(out / "steps.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    ep = aif.Episode(soft_config(1.0, 200), aif.Scene.default(), 5)
    ep.calibrate()
    for row in rows:
        rec = ep.step()
        assert rec.state.x == float(row["x"]) and rec.policy == row["policy"], row["step"]
        if rec.planned:
            assert rec.policy_logq == float(row["policy_logq"])
        else:
            assert row["policy_logq"] == ""
    assert ep.done
