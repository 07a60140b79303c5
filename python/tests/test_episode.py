"""aif.Episode: the same episode as `aif run`, zero-copy views, and the plant equations."""

import json
import math
import subprocess

import numpy as np
import pytest

import aif

WALL_CLOCK = {"wall_time_s", "steps_per_second"}


def cli_run(aif_cli, out, seed, *args):
    subprocess.run([aif_cli, "run", "--seed", str(seed), "--out", str(out), "--quiet", *args],
                   check=True)
    return json.loads((out / "summary.json").read_text())


def without_wall_clock(summary):
    return {k: v for k, v in summary.items() if k not in WALL_CLOCK}


@pytest.mark.parametrize("seed", [0, 3])
def test_summary_identical_to_aif_run(aif_cli, tmp_path, seed):
    expected = cli_run(aif_cli, tmp_path / "cli", seed)
    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed)
    ep.run()
    got = ep.summary()
    assert list(got) == list(expected)  # same fields, same order
    assert without_wall_clock(got) == without_wall_clock(expected)
    assert got["wall_time_s"] > 0 and got["steps_per_second"] > 0


def test_summary_identical_with_config_file_and_overrides(aif_cli, tmp_path):
    cfg = tmp_path / "c.yaml"
    cfg.write_text("voices:\n  memory:\n    weight: 0.3\nplant:\n  collision: ray\n")
    expected = cli_run(aif_cli, tmp_path / "cli", 5, "--config", str(cfg),
                       "--set", "voices.goal.weight=1.8", "--max-steps", "400", "--no-calibrate")
    c = aif.Config.load(str(cfg)).set("voices.goal.weight", 1.8).set("task.max_steps", 400)
    c.set("calibration.enabled", False)
    ep = aif.Episode(c, aif.Scene.default(), 5)
    ep.run()
    assert without_wall_clock(ep.summary()) == without_wall_clock(expected)


def test_logs_identical_to_aif_run(aif_cli, tmp_path):
    cli_run(aif_cli, tmp_path / "cli", 2, "--log-candidates", "--max-steps", "300")
    ep = aif.Episode(aif.Config().set("task.max_steps", 300), aif.Scene.default(), 2,
                     log=True, log_candidates=True)
    ep.calibrate()
    while not ep.done:  # stepping by hand is the same as run()
        ep.step()
    ep.write_outputs(str(tmp_path / "py"))
    for name in ["steps.csv", "candidates.csv", "map.pgm", "map.yaml", "uncertainty.pgm",
                 "visits.pgm"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name


def test_step_by_step_matches_run():
    a = aif.Episode(aif.Config(), aif.Scene.default(), 4)
    a.run()
    b = aif.Episode(aif.Config(), aif.Scene.default(), 4)
    b.calibrate()
    records = []
    while not b.done:
        records.append(b.step())
    assert without_wall_clock(a.summary()) == without_wall_clock(b.summary())
    assert [r.step for r in records] == list(range(len(records)))  # copies, not one aliased record
    assert b.reason == a.reason and b.success == a.success and b.steps == len(records)


def address(a):
    return a.__array_interface__["data"][0]


def test_views_alias_cpp_memory(episode):
    ep = episode
    nx = ny = ep.belief.nx
    for name in ["occupancy", "uncertainty", "visits", "logodds"]:
        v = getattr(ep, name)
        assert v.shape == (ny, nx) and v.dtype == np.float64
        assert v.strides == (nx * 8, 8)
        assert not v.flags.writeable and not v.flags.owndata
        assert address(v) == ep._address(name)  # no copy
        assert address(getattr(ep.belief, name)) == ep._address(name)
        with pytest.raises(ValueError):
            v[0, 0] = 1.0
    assert ep.rays.shape == (17,) and address(ep.rays) == ep._address("rays")
    assert ep.plant_state.shape == (5,) and address(ep.plant_state) == ep._address("plant_state")
    assert ep.model.shape == (5,) and address(ep.model) == ep._address("model")

    unc, vis, state, rays = ep.uncertainty, ep.visits, ep.plant_state, ep.rays
    assert np.all(unc == 1.0) and np.all(vis == 0.0)
    ep.step()
    # The old views see the new values in place.
    assert unc.min() < 1.0 and vis.max() > 0.0 and rays.min() < 4.0
    s = ep.plant_state
    assert state[0] == s[0] and state[2] == s[2]
    # [j, i] is cell (i, j): the robot's own cell was just visited.
    i, j = ep.belief.cell(s[0], s[1])
    assert vis[j, i] > 0.0


def test_scores_view(episode):
    ep = episode
    while not ep.step().planned:
        pass
    p = ep.planner
    assert p.primitive_names == ["forward", "slow_forward", "left_arc", "right_arc",
                                 "gentle_left", "gentle_right", "pivot_left", "pivot_right",
                                 "reverse"]
    assert p.voice_names == ["goal", "safety", "epistemic", "efficiency", "memory"]
    raw, weighted, total = p.raw_scores, p.weighted_scores, p.total_scores
    assert raw.shape == (9, 5) and weighted.shape == (9, 5) and total.shape == (9,)
    assert address(raw) == ep._address("raw_scores")
    assert address(weighted) == ep._address("weighted_scores")
    weights = np.array([v.weight for v in p.voices])
    assert np.allclose(weighted, raw * weights)
    assert np.allclose(total, weighted.sum(axis=1))
    assert p.last_evaluation.best == int(np.argmin(total))
    assert len(p.rollouts) == 9 and p.rollouts[0].shape == (5, 5)


def test_step_with_obeys_the_plant_equations():
    cfg = aif.Config()
    ep = aif.Episode(cfg, aif.Scene.default(), 3)
    p = cfg.to_dict()["plant"]
    dt = cfg.get("world.dt")
    commands = [(0.5, 0.3), (0.8, -0.6), (3.0, 2.0), (0.0, 0.9), (-0.4, 0.0), (1.0, -5.0)]
    checked_free = checked_blocked = 0
    for k in range(200):
        v_cmd, w_cmd = commands[k % len(commands)] if k < 60 else (1.0, 0.0)
        s = ep.plant_state.copy()
        rec = ep.step_with(v_cmd, w_cmd, routines=False)
        assert rec.policy == "external"
        u_v = min(max(v_cmd, -p["v_cmd_max"]), p["v_cmd_max"])
        u_w = min(max(w_cmd, -p["omega_cmd_max"]), p["omega_cmd_max"])
        assert (rec.command.v, rec.command.omega) == (u_v, u_w)
        assert tuple(s) == rec.state.to_tuple()
        drag = max(p["drag_floor"], 1.0 - p["d_turn"] * abs(u_w))
        v = p["a_v"] * s[3] + p["b_v"] * u_v * drag                     # (2)
        w = p["a_w"] * s[4] + p["b_w"] * u_w                            # (3)
        x = s[0] + v * math.cos(s[2]) * dt                              # (4)
        y = s[1] + v * math.sin(s[2]) * dt                              # (5)
        theta = math.remainder(s[2] + w * dt, 2 * math.pi)              # (6)
        n = ep.plant_state
        assert n[2] == pytest.approx(theta, abs=1e-12)
        if rec.blocked:                                                 # (7)-(10)
            assert (n[0], n[1]) == (s[0], s[1])
            assert n[3] == pytest.approx(p["blocked_v_factor"] * v, abs=1e-12)
            assert n[4] == pytest.approx(p["blocked_omega_factor"] * w, abs=1e-12)
            checked_blocked += 1
        else:
            assert n[0] == pytest.approx(x, abs=1e-12) and n[1] == pytest.approx(y, abs=1e-12)
            assert n[3] == pytest.approx(v, abs=1e-12) and n[4] == pytest.approx(w, abs=1e-12)
            checked_free += 1
    assert checked_free > 20 and checked_blocked > 0


def test_step_primitive():
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 3)
    rec = ep.step_primitive("pivot_left", routines=False)
    assert rec.policy == "pivot_left" and (rec.command.v, rec.command.omega) == (0.0, 0.95)
    with pytest.raises(ValueError, match="no_such"):
        ep.step_primitive("no_such")


def test_current_rays_is_what_the_next_step_senses(episode):
    ep = episode
    for _ in range(30):
        ep.step()
    predicted = ep.current_rays()
    ep.step()
    assert np.array_equal(predicted, ep.rays)
