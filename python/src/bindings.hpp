// Shared pieces of the Python bindings (module aif._aif): the handles that carry a Config or a
// Scene together with the name its errors are reported under, and zero-copy NumPy views.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/batch/collect_return.hpp"
#include "aif/config.hpp"
#include "aif/recorded_episode.hpp"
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
// A new array owning a copy of `count` elements of T at `data`; `dtype` overrides T's (bool
// over uint8_t). pybind11 copies the data when no base object is given.
template <class T>
py::array fresh(const T* data, size_t count, py::dtype dtype = py::dtype::of<T>()) {
  return py::array(dtype, {static_cast<py::ssize_t>(count)}, {static_cast<py::ssize_t>(sizeof(T))}, data);
}
template <class T>
py::array fresh(const std::vector<T>& v, py::dtype dtype = py::dtype::of<T>()) {
  return fresh(v.data(), v.size(), dtype);
}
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
  // RuntimeError naming `what` if the planner that owns `voice` is stepping: a change to one
  // of its voices (weight, enabled) is a change to that planner, refused from any thread.
  static void check_voice(const Voice& voice, const char* what);
  // The stepping episode's Python object (what views handed to its voices keep alive), or an
  // empty handle when `planner` is not stepping.
  static py::handle owner(const Planner& planner);

 private:
  const Planner* planner_;
};

// The C++ episode of the aif.Episode `episode`, for a call (`what`, e.g. "Renderer.render") that
// reads it: TypeError for anything else, RuntimeError while another thread steps it (Stepping).
const Episode& read_episode(const py::handle& episode, const char* what);

// Steps the aif.Episode `episode` once with step(its RecordedEpisode), as Episode.step does:
// under the stepping guard, refused once the episode has ended; `what` names the call.
const StepRecord& step_episode(const py::handle& episode, const char* what,
                               const std::function<const StepRecord&(RecordedEpisode&)>& step);
// v and omega of a command: finite numbers (the plant would integrate a NaN into the pose);
// ValueError naming `what` otherwise.
void check_command(double v, double omega, const char* what);

// An episode seed from Python: an int in [0, 2**64 - 1] (a NumPy integer too); ValueError
// naming `what` for another number, TypeError for what is not an integer. Each seed of a list
// with seed_values (what[i] in the messages).
uint64_t seed_value(const py::handle& seed, const std::string& what);
std::vector<uint64_t> seed_values(const py::handle& seeds, const std::string& what);

// The task's reward weights from Python's {term: weight}: ValueError naming `what` for an
// unknown term or a weight that is not finite.
RewardWeights reward_weights(const std::map<std::string, double>& terms, const std::string& what);

// Text from Python echoed in a message: in double quotes, control characters (a NUL, a
// newline, ESC) written as \xNN, cut with "..." past 80 characters, so a message stays one
// whole line whatever was typed.
std::string quoted(const std::string& text);
// `text` when it holds no control character; ValueError naming `what` (and the text, quoted)
// otherwise. For names and keys, which never hold one, so the library's messages never cut
// at a NUL nor break a line.
const std::string& plain_text(const std::string& text, const char* what);

// The episode in slot `slot` of the aif.EpisodeBatch `batch`, for a call (`what`) that reads
// it: TypeError for anything else, IndexError for a slot out of range, RuntimeError while the
// batch steps on another thread.
const Episode& read_batch_episode(const py::handle& batch, size_t slot, const char* what);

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
void bind_collect_return(py::module_& m);  // collect_return.cpp: aif._aif.CollectReturnTask
void bind_render(py::module_& m);  // only with the renderer (AIF_PY_WITH_RENDER)

}  // namespace aif::py_bindings
