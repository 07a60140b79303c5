"""Episode.plant_params is the true plant now: faults.plant_change alters it mid-episode, and
Python must see the change (the config's plant.params stays as it was)."""

import pytest

import aif


def test_plant_params_follow_a_plant_change():
    c = aif.Config().set("faults.plant_change_step", 5)
    c.set("faults.plant_change_a_v", 0.5).set("faults.plant_change_b_v", 0.8)
    ep = aif.Episode(c, aif.Scene.default(), 3)
    before = ep.plant_params.to_dict()
    assert before["a_v"] == c.get("plant.a_v") and before["b_v"] == c.get("plant.b_v")
    for _ in range(5):
        ep.step()
    assert ep.plant_params.to_dict() == before  # the change happens at step 5
    ep.step()
    after = ep.plant_params.to_dict()
    assert after["a_v"] == pytest.approx(0.5 * before["a_v"])
    assert after["b_v"] == pytest.approx(0.8 * before["b_v"])
    assert (after["a_w"], after["b_w"], after["d_turn"]) == (
        before["a_w"], before["b_w"], before["d_turn"])
    assert c.get("plant.a_v") == before["a_v"]
