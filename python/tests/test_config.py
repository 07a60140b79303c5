"""aif.Config / aif.Scene: defaults, overrides, and the CLI's checks raised as ValueError."""

import re
import subprocess

import pytest

import aif


def test_defaults_and_set():
    c = aif.Config()
    assert c.get("voices.goal.weight") == 2.2
    assert c.get("plant.collision") == "sweep"
    assert c.get("primitives.forward") == [1.0, 0.0]
    assert c.get("calibration.enabled") is True
    assert c.set("voices.goal.weight", 1.5) is c
    c.set("plant.collision", "ray").set("primitives.forward", (0.8, 0)).set("map.cells", 36)
    d = c.to_dict()
    assert d["voices"]["goal"]["weight"] == 1.5
    assert d["plant"]["collision"] == "ray"
    assert d["primitives"]["forward"] == [0.8, 0.0]
    assert d["map"]["cells"] == 36
    assert isinstance(d["map"]["cells"], int)


def test_to_dict_covers_every_key():
    d = aif.Config().to_dict()
    for key in aif.Config.keys():
        node = d
        for part in key.split("."):
            node = node[part]
        assert not isinstance(node, dict), key


def test_to_yaml_is_what_aif_config_prints(aif_cli):
    printed = subprocess.run([aif_cli, "config", "--set", "voices.memory.weight=0.3"],
                             check=True, capture_output=True, text=True).stdout
    assert aif.Config().set("voices.memory.weight", 0.3).to_yaml() == printed


@pytest.mark.parametrize("key,value,fragment", [
    ("voices.goal.wieght", 1.0, "voices.goal.wieght"),
    ("no_such_group.x", 1, "no_such_group.x"),
    ("voices.goal.weight", "abc", "voices.goal.weight"),
    ("voices.goal.weight", float("nan"), "voices.goal.weight"),
    ("voices.goal.weight", float("inf"), "voices.goal.weight"),
    ("voices.goal.weight", -1.0, "voices.goal.weight"),
    ("map.cells", 2.5, "map.cells"),
    ("plant.collision", "laser", "plant.collision"),
    ("primitives.forward", [1, 2, 3], "primitives.forward"),
])
def test_bad_entries_raise_value_error_naming_the_key(key, value, fragment):
    with pytest.raises(ValueError) as e:
        aif.Config().set(key, value)
    message = str(e.value)
    assert fragment in message
    assert "\n" not in message


def test_messages_are_the_cli_ones(aif_cli):
    r = subprocess.run([aif_cli, "config", "--set", "voices.goal.wieght=1"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        aif.Config().set("voices.goal.wieght", 1)
    assert str(e.value) in r.stderr


def test_cross_entry_checks_at_validate_and_episode():
    c = aif.Config().set("map.logodds_min", 0.0).set("map.logodds_max", 0.0)
    with pytest.raises(ValueError, match="map.logodds_min"):
        c.validate()
    with pytest.raises(ValueError, match="map.logodds_min"):
        aif.Episode(c, aif.Scene.default(), 0)


def test_load_file(tmp_path):
    p = tmp_path / "c.yaml"
    p.write_text("voices:\n  memory:\n    weight: 0.3\ntask:\n  max_steps: 77\n")
    c = aif.Config.load(str(p))
    assert c.get("voices.memory.weight") == 0.3
    assert c.get("task.max_steps") == 77
    assert c.source == str(p)
    bad = tmp_path / "bad.yaml"
    bad.write_text("voices:\n  memory:\n    wait: 0.3\n")
    with pytest.raises(ValueError, match="voices.memory.wait"):
        aif.Config.load(str(bad))
    with pytest.raises(ValueError):
        aif.Config.load(str(tmp_path / "missing.yaml"))


def test_scene_default_and_load(tmp_path):
    s = aif.Scene.default()
    assert (s.width, s.height) == (6.0, 6.0)
    assert len(s.obstacles) == 5
    p = tmp_path / "room.yaml"
    p.write_text(s.to_yaml())
    t = aif.Scene.load(str(p))
    assert t.to_yaml() == s.to_yaml()
    p.write_text("room: {width: 6.0, height: 6.0}\nhome: [9.0, 0.8]\nobject: [4.8, 4.8]\n")
    with pytest.raises(ValueError, match="home"):
        aif.Episode(aif.Config(), aif.Scene.load(str(p)), 0)
    p.write_text("room: {width: 6.0, height: 6.0}\nhome: [0.8, 0.8]\nobjekt: [4.8, 4.8]\n")
    with pytest.raises(ValueError, match="objekt"):
        aif.Scene.load(str(p))


@pytest.mark.skipif(not hasattr(aif.Scene, "random"), reason="library without random scenes")
def test_random_scene():
    a, b = aif.Scene.random(7), aif.Scene.random(7)
    assert a.to_yaml() == b.to_yaml()
    assert aif.Scene.random(8).to_yaml() != a.to_yaml()
    assert len(aif.Scene.random(7, obstacles=3, clutter=0.05).obstacles) >= 3
    a.validate(aif.Config())
    with pytest.raises(ValueError, match="clutter"):
        aif.Scene.random(1, clutter=0.9)
    with pytest.raises(ValueError, match="clutterr"):
        aif.Scene.random(1, clutterr=0.1)


def test_lists_choices_and_sections():
    c = aif.Config()
    assert c.get("planner.voices") == ["goal", "safety", "epistemic", "efficiency", "memory"]
    c.set("planner.voices", ["memory", "goal"])
    assert c.to_dict()["planner"]["voices"] == ["memory", "goal"]
    assert c.get("controller.kind") == "aif"
    assert c.set("controller.kind", "random").get("controller.kind") == "random"
    assert c.get("random_scene")["obstacles"] == 6
    assert c.get("voices.goal") == c.to_dict()["voices"]["goal"]
    for missing in ["plant.params", "plant.a_v.x", "voices.go", "nothing"]:
        with pytest.raises(KeyError):
            c.get(missing)
    with pytest.raises(ValueError, match="controller.kind: expected one of aif|reactive|random"):
        c.set("controller.kind", "greedy")


@pytest.mark.skipif(not hasattr(aif.Scene, "random"), reason="library without random scenes")
def test_random_scene_knobs_are_config_keys():
    c = aif.Config().set("random_scene.obstacles", 3).set("random_scene.clutter", 0.05)
    assert aif.Scene.random(7, c).to_yaml() == aif.Scene.random(7, obstacles=3, clutter=0.05).to_yaml()
    assert aif.Scene.random(7, c, obstacles=6, clutter=0.12).to_yaml() == aif.Scene.random(7).to_yaml()
    with pytest.raises(ValueError, match="random_scene.obstacles: expected an integer"):
        aif.Scene.random(1, obstacles=2.5)


def test_presets_load_like_the_cli():
    assert aif.Config.presets() == ["paper", "default", "navigator"]
    paper = aif.Config.preset("paper")
    assert paper.get("plant.collision") == "ray"
    assert paper.get("voices.safety.blocked_penalty") == 0.0
    assert paper.get("escape.blocked_is_contact") is False
    nav = aif.Config.preset("navigator").set("navigation.inflation", 0.4)
    assert nav.get("voices.goal.distance") == "field"
    assert nav.get("navigation.inflation") == 0.4
    with pytest.raises(ValueError, match="unknown preset"):
        aif.Config.preset("papper")
    ep = aif.Episode(aif.Config.preset("navigator"), aif.Scene.default(), seed=1)
    ep.run()
    assert ep.success


@pytest.mark.skipif(not hasattr(aif.Scene, "random"), reason="library without random scenes")
def test_random_scene_families():
    # The family is the key random_scene.family, like any other knob.
    divider = aif.Scene.random(3, family="divider")
    assert divider.to_yaml() == aif.Scene.random(3, family="divider").to_yaml()
    assert divider.to_yaml() != aif.Scene.random(3).to_yaml()
    house = aif.Scene.random(3, family="house")
    assert 9.0 <= house.width <= 12.0 and 9.0 <= house.height <= 12.0
    assert aif.Scene.random(3, aif.Config().set("random_scene.family", "house")).to_yaml() == house.to_yaml()
    with pytest.raises(ValueError, match=re.escape("random_scene.family: expected one of furnished|divider|")):
        aif.Scene.random(3, family="maze")
    with pytest.raises(ValueError, match="the divider family draws its own furniture"):
        aif.Scene.random(3, family="divider", obstacles=2)
