// Shared pieces of the Python bindings (module aif._aif): the handles that carry a Config or a
// Scene together with the name its errors are reported under, and zero-copy NumPy views.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/config.hpp"
#include "aif/episode.hpp"
#include "aif/scene.hpp"

#include "aif/planner.hpp"

// The planner owns its voices through unique_ptr: never copied (pybind11 would infer a copy
// from std::vector's unconditional copy constructor).
template <>
struct pybind11::detail::is_copy_constructible<aif::Planner> : std::false_type {};

namespace aif::py_bindings {

namespace py = pybind11;

// A Config plus the source its cross-entry errors name (like the CLI: "config" or the file).
struct ConfigHandle {
  Config config;
  std::string source = "config";
};

// A Scene plus the source its validation errors name ("default scene" or the file).
struct SceneHandle {
  Scene scene = default_scene();
  std::string source = "default scene";
};

// A read-only NumPy view of `data` (no copy). `base` keeps the owner of the memory alive for
// as long as the view lives; it must be a live Python object (pybind11 copies otherwise).
py::array readonly_view(const double* data, std::vector<py::ssize_t> shape,
                        std::vector<py::ssize_t> strides, py::handle base);
// NumPy's bool dtype, from its type number: py::dtype("bool") parses a buffer format string
// in Python (tens of us under load), which matters where every step makes several arrays.
inline py::dtype numpy_bool() { return py::dtype::of<bool>(); }
// A read-only (n,) view of n contiguous doubles.
py::array readonly_vector(const double* data, size_t n, py::handle base);
// A read-only (rows, cols) view of a row-major block.
py::array readonly_matrix(const double* data, size_t rows, size_t cols, py::handle base);

// While an aif.Episode steps (or calibrates), its planner is marked as stepping, on the thread
// that steps it, with the Episode's Python object as its owner. Episode.run() releases the
// GIL, so without this another Python thread could step the same episode, add a voice or read
// its summary mid-step; and a Python voice could step its own episode from inside the step.
// Every access to the registry happens with the GIL held.
class Stepping {
 public:
  // RuntimeError naming `what` ("Episode.step", ...) if `planner` is stepping already.
  Stepping(const Planner& planner, py::handle owner, const char* what);
  ~Stepping();
  Stepping(const Stepping&) = delete;
  Stepping& operator=(const Stepping&) = delete;

  // What a call may do while the episode steps: a change (step, add a voice) never; a read
  // only from the stepping thread itself, that is from inside one of its Python voices, where
  // the C++ step is paused at a known point.
  enum class Access { kRead, kChange };
  // RuntimeError naming `what` unless `access` is allowed now.
  static void check(const Planner& planner, Access access, const char* what);
  // The stepping episode's Python object (what views handed to its voices keep alive), or an
  // empty handle when `planner` is not stepping.
  static py::handle owner(const Planner& planner);

 private:
  const Planner* planner_;
};

// The C++ episode of the aif.Episode `episode`, for a call (`what`, e.g. "Renderer.render") that
// reads it: TypeError for anything else, RuntimeError while another thread steps it (Stepping).
const Episode& read_episode(const py::handle& episode, const char* what);

// JSON (summary.json's document) as plain Python objects, key order kept.
py::object json_to_python(const nlohmann::ordered_json& j);

// The YAML text of a Python value (bool, int, float, str or a sequence of them), as it would
// follow "key=" in `--set key=value`. TypeError for other values.
std::string yaml_text(const py::handle& value);

void bind_config(py::module_& m);
void bind_scene(py::module_& m);
void bind_state(py::module_& m);
void bind_planner(py::module_& m);
void bind_episode(py::module_& m);
void bind_batch(py::module_& m);   // batch.cpp: aif._aif.EpisodeBatch
void bind_render(py::module_& m);  // only with the renderer (AIF_PY_WITH_RENDER)

}  // namespace aif::py_bindings
