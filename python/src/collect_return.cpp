// aif._aif.CollectReturnTask: the collect-and-return task's observation and reward
// (include/aif/batch/collect_return.hpp) for aif.gym's CollectReturnEnv, the same definitions
// the EpisodeBatch of aif.vector uses. One call a step: the step of the aif.Episode, its
// reward and flags, and the observation dict.
#include <pybind11/stl.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "aif/batch/collect_return.hpp"
#include "aif/error.hpp"
#include "aif/recorded_episode.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

// aif.gym's observation dict, keys sorted (as gymnasium.spaces.Dict orders them).
py::dict observation(const Episode& e) {
  const TaskObservation o = observe_task(e);
  const size_t rays = e.ray_fan().angles.size();
  py::array_t<double> ranges(static_cast<py::ssize_t>(rays));
  current_rays(e, std::span<double>(ranges.mutable_data(), rays));
  const double velocities[2] = {o.v, o.omega};
  py::dict d;
  d["goal_bearing"] = fresh(&o.goal_bearing, 1);
  d["goal_distance"] = fresh(&o.goal_distance, 1);
  d["has_object"] = fresh(&o.has_object, 1);
  d["rays"] = ranges;
  d["velocities"] = fresh(velocities, 2);
  return d;
}

py::dict weights_dict(const RewardWeights& w) {
  py::dict d;
  d["progress"] = w.progress;
  d["pickup"] = w.pickup;
  d["home"] = w.home;
  d["blocked"] = w.blocked;
  return d;
}

class TaskHandle {
 public:
  explicit TaskHandle(const std::map<std::string, double>& weights)
      : weights_(reward_weights(weights, "CollectReturnTask")) {}
  const RewardWeights& weights() const { return weights_; }

  // The step `step` makes of the aif.Episode `episode`, with its reward, flags and observation:
  // (observation, reward, terminated, truncated, routine, record).
  template <class F>
  py::tuple step(const py::object& episode, const char* what, F&& f) const {
    TaskStepStart start;
    TaskStepResult result;
    const StepRecord& r = step_episode(episode, what, [&](RecordedEpisode& run) -> const StepRecord& {
      start = task_step_start(run.episode());
      const StepRecord& rec = f(run);
      result = task_step_result(weights_, start, run.episode(), rec);
      return rec;
    });
    const Episode& e = read_episode(episode, what);
    return py::make_tuple(observation(e), result.reward, result.terminated, result.truncated,
                          result.routine, r);
  }

 private:
  RewardWeights weights_;
};

}  // namespace

RewardWeights reward_weights(const std::map<std::string, double>& terms, const std::string& what) {
  RewardWeights w;
  for (const auto& [key, value] : terms) {
    double* term = key == "progress" ? &w.progress
                   : key == "pickup" ? &w.pickup
                   : key == "home"   ? &w.home
                   : key == "blocked" ? &w.blocked
                                      : nullptr;
    if (!term)
      throw InputError(what + ": reward: unknown term " + quoted(key) +
                       "; expected progress, pickup, home or blocked");
    if (!std::isfinite(value))
      throw InputError(what + ": reward: " + key + ": expected a finite number, got " +
                       py::repr(py::float_(value)).cast<std::string>());
    *term = value;
  }
  return w;
}

void bind_collect_return(py::module_& m) {
  py::class_<TaskHandle>(m, "CollectReturnTask", R"doc(
The collect-and-return task of aif.gym's CollectReturnEnv: its observation and its reward, the
C++ definitions that aif.EpisodeBatch (aif.vector) uses too. reward: overrides of the default
weights (default_weights()); ValueError for an unknown term or a value that is not finite.)doc")
      .def(py::init<const std::map<std::string, double>&>(),
           py::arg("reward") = std::map<std::string, double>{})
      .def_static("default_weights", [] { return weights_dict(RewardWeights{}); },
                  "The reward's default weights: progress, pickup, home, blocked.")
      .def_property_readonly("weights", [](const TaskHandle& t) { return weights_dict(t.weights()); })
      .def("observe",
           [](const TaskHandle&, const py::object& episode) {
             return observation(read_episode(episode, "CollectReturnTask.observe"));
           },
           py::arg("episode"), "The observation dict of the aif.Episode as it is now (fresh arrays).")
      .def(
          "step_primitive",
          [](const TaskHandle& t, const py::object& episode, int index, bool routines) {
            return t.step(episode, "CollectReturnTask.step_primitive", [&](RecordedEpisode& run) -> const StepRecord& {
              const auto& primitives = run.episode().planner().primitives();
              if (index < 0 || static_cast<size_t>(index) >= primitives.size())
                throw InputError("CollectReturnTask.step_primitive: action " + std::to_string(index) +
                                 ": expected a primitive in [0, " + std::to_string(primitives.size() - 1) + "]");
              return run.step_primitive(primitives[static_cast<size_t>(index)].name, routines);
            });
          },
          py::arg("episode"), py::arg("index"), py::arg("routines") = true,
          "One step of the episode with the primitive of that index: (observation, reward, "
          "terminated, truncated, routine, record).")
      .def(
          "step_command",
          [](const TaskHandle& t, const py::object& episode, double v, double omega, bool routines) {
            return t.step(episode, "CollectReturnTask.step_command", [&](RecordedEpisode& run) -> const StepRecord& {
              check_command(v, omega, "CollectReturnTask.step_command");
              return run.step_with(Command{v, omega}, routines);
            });
          },
          py::arg("episode"), py::arg("v"), py::arg("omega"), py::arg("routines") = true,
          "One step with the command (v_cmd, omega_cmd): as step_primitive.");
}

}  // namespace aif::py_bindings
