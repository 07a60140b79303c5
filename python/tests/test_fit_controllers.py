"""Fitting a Python controller's choices: the Gymnasium env's Discrete(9) and the Episode API
write run folders that `aif fit` replays under the planner as an observer."""

import json
import math
import subprocess

import aif
from aif.gym import CollectReturnEnv


def steer(bearing, nearest_ray):
    """A hand-made controller of primitives: back off when close, else turn toward the goal."""
    if nearest_ray < 0.25:
        return "reverse"
    if abs(bearing) < 0.25:
        return "forward"
    if abs(bearing) < 0.9:
        return "gentle_left" if bearing > 0 else "gentle_right"
    return "pivot_left" if bearing > 0 else "pivot_right"


def fit(aif_cli, folder, out):
    done = subprocess.run([aif_cli, "fit", "--quiet", "--out", str(out), str(folder)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads((out / "fit.json").read_text())


def test_a_gym_controller_of_primitives_is_fitted_from_its_run_folder(tmp_path, aif_cli):
    env = CollectReturnEnv(log=True, max_steps=300)
    names = env.primitive_names
    obs, _ = env.reset(seed=5)
    steps = routine_steps = 0
    while True:
        action = names.index(steer(float(obs["goal_bearing"][0]), float(obs["rays"].min())))
        obs, _, terminated, truncated, info = env.step(action)
        steps += 1
        routine_steps += info["routine"]
        if terminated or truncated:
            break
    env.write_outputs(tmp_path / "run")
    j = fit(aif_cli, tmp_path / "run", tmp_path / "fit")
    source = j["sources"][0]
    assert source["source"] == "replay"
    assert source["controller"] == "primitives"
    assert source["steps"] == steps
    assert source["routine_steps"] == routine_steps
    assert source["decisions"] == steps - routine_steps
    # Every choice was a primitive: none needed assigning.
    assert source["assignment"]["primitives"] == source["decisions"]
    assert source["assignment"]["nearest"] == 0
    # A controller that turns toward the goal prefers what the goal voice prefers.
    goal = next(p for p in j["parameters"] if p["name"] == "goal")
    assert goal["estimate"] > 0


def test_episode_api_commands_are_assigned_to_the_nearest_primitive(tmp_path, aif_cli):
    ep = aif.Episode(aif.Config(), aif.Scene.default(), 9, log=True)
    ep.calibrate()
    for _ in range(200):
        ep.step_with(0.7, max(-1.2, min(1.2, 1.5 * ep.observation.goal_bearing)))
        if ep.done:
            break
    ep.write_outputs(str(tmp_path / "run"))
    j = fit(aif_cli, tmp_path / "run", tmp_path / "fit")
    a = j["sources"][0]["assignment"]
    assert a["nearest"] > 0
    assert a["nearest"] + a["primitives"] == j["sources"][0]["decisions"]
    # Every command's v is 0.7: its error is its distance to some primitive's v.
    v_errors = {round(abs(0.7 - v), 12) for _, v, _ in ep.planner.primitives}
    assert round(a["max_v_error"], 12) in v_errors
    assert 0 < a["mean_v_error"] <= a["max_v_error"]
    assert math.isfinite(a["mean_omega_error"])
