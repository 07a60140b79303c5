// aif.Scene: the room (walls, furniture boxes, home, object), read and checked by scene_io.
#include <pybind11/stl.h>

#include "aif/scene_io.hpp"
#include "bindings.hpp"

// Procedural rooms come with the evaluation work (issue 4); bound when the library has them.
#if __has_include("aif/random_scene.hpp")
#include "aif/random_scene.hpp"
#define AIF_PY_RANDOM_SCENE 1
#endif

namespace aif::py_bindings {

#ifdef AIF_PY_RANDOM_SCENE
namespace {

// Scene.random(seed, config=None, **params): every RandomSceneParams field by name.
SceneHandle random_scene_from_python(uint64_t seed, const ConfigHandle* config,
                                     const py::kwargs& params) {
  RandomSceneParams p;
  for (const auto& [key, value] : params) {
    const std::string k = key.cast<std::string>();
    auto number = [&](double& field) { field = value.cast<double>(); };
    auto integer = [&](int& field) {
      if (!PyIndex_Check(value.ptr()))
        throw py::value_error("random scene: " + k + ": expected an integer");
      field = value.cast<int>();
    };
    if (k == "width") number(p.width);
    else if (k == "height") number(p.height);
    else if (k == "obstacles") integer(p.obstacles);
    else if (k == "clutter") number(p.clutter);
    else if (k == "clutter_max") number(p.clutter_max);
    else if (k == "min_gap") number(p.min_gap);
    else if (k == "narrow_gaps") integer(p.narrow_gaps);
    else if (k == "narrow_gap") number(p.narrow_gap);
    else if (k == "dead_ends") integer(p.dead_ends);
    else if (k == "flush_fraction") number(p.flush_fraction);
    else if (k == "min_separation") number(p.min_separation);
    else if (k == "clearance") number(p.clearance);
    else
      throw py::value_error("random scene: " + k +
                            ": unknown parameter (width, height, obstacles, clutter, clutter_max, "
                            "min_gap, narrow_gaps, narrow_gap, dead_ends, flush_fraction, "
                            "min_separation, clearance)");
  }
  const Config c = config ? config->config : Config{};
  validate_random_scene_params(p, c);
  return SceneHandle{random_scene(p, c, seed).scene, "random scene " + std::to_string(seed)};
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
          [](const std::string& path) { return SceneHandle{load_scene_file(path), path}; },
          py::arg("path"), "A scene YAML file.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source) {
            return SceneHandle{parse_scene_yaml(text, source), source};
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
the object for the robot of `config`. Keyword parameters: width, height, obstacles, clutter,
clutter_max, min_gap, narrow_gaps, narrow_gap, dead_ends, flush_fraction, min_separation,
clearance (include/aif/random_scene.hpp has their meaning and defaults).)doc")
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
      .def_readonly("source", &SceneHandle::source)
      .def("__repr__", [](const SceneHandle& s) {
        return "<aif.Scene " + s.source + ": " + std::to_string(s.scene.obstacles.size()) +
               " obstacles>";
      });
}

}  // namespace aif::py_bindings
