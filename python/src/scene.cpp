// aif.Scene: the room (walls, furniture boxes, home, object), read and checked by scene_io.
#include <pybind11/stl.h>

#include <algorithm>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/scene_io.hpp"
#include "bindings.hpp"

// Procedural rooms, bound when the library has them.
#if __has_include("aif/random_scene.hpp")
#include "aif/random_scene.hpp"
#define AIF_PY_RANDOM_SCENE 1
#endif

namespace aif::py_bindings {

#ifdef AIF_PY_RANDOM_SCENE
namespace {

// Scene.random(seed, config=None, **params): each parameter is the config key
// random_scene.<name>, set (and checked) as `--set` would, on a copy of `config`.
SceneHandle random_scene_from_python(uint64_t seed, const ConfigHandle* config,
                                     const py::kwargs& params) {
  Config c = config ? config->config : Config{};
  const std::string prefix = "random_scene.";
  std::vector<std::string> names;
  for (const std::string& key : config_keys())
    if (key.compare(0, prefix.size(), prefix) == 0) names.push_back(key.substr(prefix.size()));
  for (const auto& [key, value] : params) {
    const std::string k = key.cast<std::string>();
    if (std::find(names.begin(), names.end(), k) == names.end()) {
      std::string list;
      for (const std::string& n : names) (list += list.empty() ? "" : ", ") += n;
      throw py::value_error("random scene: " + k + ": unknown parameter (" + list + ")");
    }
    set_config_entry(prefix + k, yaml_text(value), "random scene", c);
  }
  validate_random_scene_params(c);
  return SceneHandle{random_scene(c, seed).scene, "random scene " + std::to_string(seed)};
}

}  // namespace
#endif

void bind_scene(py::module_& m) {
  py::class_<SceneHandle>(m, "Scene", R"doc(
The room: walls, furniture boxes, home and object (the scene format of README "Scenes").

    s = aif.Scene.default()        # the built-in furnished room
    s = aif.Scene.load("room.yaml")

Errors raise ValueError naming the file and the key. The geometry is checked against the
robot (validate(config)) when an Episode is made.)doc")
      .def(py::init<>(), "The built-in room (same as Scene.default()).")
      .def_static("default", [] { return SceneHandle{}; }, "The built-in furnished room.")
      .def_static(
          "load",
          [](const std::string& path) { return SceneHandle{load_scene_file(plain_text(path, "Scene.load: path")), path}; },
          py::arg("path"), "A scene YAML file.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source) {
            // YAML allows no NUL; the messages would be cut at one.
            if (text.find('\0') != std::string::npos)
              throw InputError(plain_text(source, "Scene.from_yaml: source") +
                               ": a NUL character in the text (YAML allows none)");
            return SceneHandle{parse_scene_yaml(text, plain_text(source, "Scene.from_yaml: source")), source};
          },
          py::arg("text"), py::arg("source") = "scene", "A scene from YAML text.")
      .def(
          "validate",
          [](const SceneHandle& s, const ConfigHandle* c) {
            validate_scene(s.scene, c ? c->config : Config{}, s.source);
          },
          py::arg("config") = nullptr,
          "Geometry checks against the robot of `config` (default config if None).")
      .def("to_yaml", [](const SceneHandle& s) { return scene_to_yaml(s.scene); })
#ifdef AIF_PY_RANDOM_SCENE
      .def_static("random", &random_scene_from_python, py::arg("seed"), py::arg("config") = nullptr,
                  R"doc(
A procedural room for `seed` (the same seed always gives the same room), reachable from home to
the object for the robot of `config`. Keyword parameters override the config keys
random_scene.*: family ("furnished", "divider", "zigzag", "utrap", "corridor", "narrow-door",
"house"), width, height, obstacles, clutter, clutter_max, min_gap, narrow_gaps, narrow_gap,
dead_ends, flush_fraction, min_separation, clearance (`aif config` has their meaning and
defaults; docs/scenes.md the families), e.g. aif.Scene.random(3, family="divider").)doc")
#endif
      .def_property_readonly("width", [](const SceneHandle& s) { return s.scene.width; })
      .def_property_readonly("height", [](const SceneHandle& s) { return s.scene.height; })
      .def_property_readonly("home", [](const SceneHandle& s) { return s.scene.home; },
                             "Nominal home (m); each episode jitters it by task.jitter.")
      .def_property_readonly("object", [](const SceneHandle& s) { return s.scene.object; },
                             "Nominal object position (m).")
      .def_property_readonly(
          "obstacles",
          [](const SceneHandle& s) {
            py::list l;
            for (const Obstacle& o : s.scene.obstacles)
              l.append(py::dict(py::arg("center") = o.center, py::arg("size") = o.size,
                                py::arg("height") = o.height, py::arg("yaw_deg") = o.yaw_deg));
            return l;
          },
          "Furniture boxes as dicts (center, size = full lengths, height, yaw_deg).")
      .def_property_readonly(
          "object_prior",
          [](const SceneHandle& s) -> py::object {
            if (!s.scene.object_prior) return py::none();
            py::list regions;
            for (const PriorRegion& r : s.scene.object_prior->regions)
              regions.append(py::dict(py::arg("center") = r.center, py::arg("size") = r.size,
                                      py::arg("weight") = r.weight, py::arg("yaw_deg") = r.yaw_deg));
            return py::dict(py::arg("background") = s.scene.object_prior->background,
                            py::arg("regions") = regions);
          },
          "The object search's prior from the scene file (a dict: background, regions of center, "
          "size, weight, yaw_deg), or None: uniform.")
      .def_readonly("source", &SceneHandle::source)
      .def("__repr__", [](const SceneHandle& s) {
        return "<aif.Scene " + s.source + ": " + std::to_string(s.scene.obstacles.size()) +
               " obstacles>";
      });
}

}  // namespace aif::py_bindings
