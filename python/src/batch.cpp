// aif._aif.EpisodeBatch: the library's EpisodeBatch (include/aif/batch/episode_batch.hpp) for
// aif.vector.CollectReturnVectorEnv. Its buffers are read-only NumPy views of the batch's own
// memory (no copy, the same addresses for the batch's life), overwritten by every step and
// reset; the steps release the GIL.
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/batch/episode_batch.hpp"
#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/phase.hpp"
#include "aif/scene_io.hpp"
#include "batch_returns.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

template <class Words>
size_t word_index(const Words& words, const std::string& word, const char* what) {
  std::string all;
  for (size_t k = 0; k < words.size(); ++k) {
    if (word == words[k]) return k;
    all += (k ? "|" : "") + std::string(words[k]);
  }
  throw InputError(std::string("EpisodeBatch: ") + what + ": expected one of " + all + ", got " + quoted(word));
}

// An aif._aif.EpisodeBatch: the batch, and a flag that refuses a second call while one runs
// without the GIL (from another Python thread).
class BatchHandle {
 public:
  BatchHandle(const Config& config, std::vector<Scene> scenes, const std::vector<uint64_t>& seeds,
              const BatchOptions& options)
      : batch_(config, std::move(scenes), seeds, options) {}

  EpisodeBatch& batch() { return batch_; }
  const EpisodeBatch& batch() const { return batch_; }

  // Runs f() on the batch without the GIL; RuntimeError if another thread is inside already.
  template <class F>
  void busy(const char* what, F&& f) {
    if (busy_.exchange(true)) {
      throw std::runtime_error(std::string("aif.EpisodeBatch.") + what +
                               ": the batch is stepping on another thread; call it between steps");
    }
    struct Clear {
      std::atomic<bool>& flag;
      ~Clear() { flag = false; }
    } clear{busy_};
    py::gil_scoped_release nogil;
    f();
  }

  // RuntimeError if a step runs on another thread (what it reads is being written).
  void check_idle(const char* what) const {
    if (busy_.load()) {
      throw std::runtime_error(std::string("aif.EpisodeBatch.") + what +
                               ": the batch is stepping on another thread; read it between steps");
    }
  }

 private:
  EpisodeBatch batch_;
  std::atomic<bool> busy_{false};
};

// A read-only view of `rows` x `cols` elements of T at `data` (row-major), or of `rows` when
// cols is 0; `dtype` overrides T's (bool over uint8_t).
template <class T>
py::array view(const std::vector<T>& v, size_t rows, size_t cols, py::handle base,
               py::dtype dtype = py::dtype::of<T>()) {
  const auto e = static_cast<py::ssize_t>(sizeof(T));
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(rows)}, strides{cols ? static_cast<py::ssize_t>(cols) * e : e};
  if (cols) {
    shape.push_back(static_cast<py::ssize_t>(cols));
    strides.push_back(e);
  }
  py::array a(dtype, shape, strides, v.data(), base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

// The observation buffers as aif.gym's observation dict, batched: (N, 1), (N, 1), (N, 1) int8,
// (N, R), (N, 2), and the pose (N, 3).
py::dict observation_views(const BatchObservation& o, size_t n, size_t rays, py::handle base) {
  py::dict d;
  d["goal_bearing"] = view(o.goal_bearing, n, 1, base);
  d["goal_distance"] = view(o.goal_distance, n, 1, base);
  d["has_object"] = view(o.has_object, n, 1, base);
  d["rays"] = view(o.rays, n, rays, base);
  d["velocities"] = view(o.velocities, n, 2, base);
  d["pose"] = view(o.pose, n, 3, base);
  return d;
}

// A dict of read-only (N,) views of one-value-per-slot buffers, in the order added; flags
// (0/1 in uint8_t) as NumPy bool.
class SlotViews {
 public:
  SlotViews(size_t n, py::handle base) : n_(n), base_(base) {}
  template <class T>
  SlotViews& add(const char* key, const std::vector<T>& v) {
    d_[key] = view(v, n_, 0, base_);
    return *this;
  }
  SlotViews& flag(const char* key, const std::vector<uint8_t>& v) {
    d_[key] = view(v, n_, 0, base_, numpy_bool());
    return *this;
  }
  py::dict dict() const { return d_; }

 private:
  size_t n_;
  py::handle base_;
  py::dict d_;
};

const BatchHandle& handle(const py::object& self) { return self.cast<const BatchHandle&>(); }

}  // namespace

const Episode& read_batch_episode(const py::handle& batch, size_t slot, const char* what) {
  if (!py::isinstance<BatchHandle>(batch)) {
    throw py::type_error(std::string("aif.") + what + ": expected an aif.EpisodeBatch, got " +
                         py::str(py::type::handle_of(batch).attr("__name__")).cast<std::string>());
  }
  const auto& h = batch.cast<const BatchHandle&>();
  h.check_idle(what);
  if (slot >= h.batch().size())
    throw py::index_error(std::string("aif.") + what + ": slot " + std::to_string(slot) + ": expected one in [0, " +
                          std::to_string(h.batch().size() - 1) + "]");
  return h.batch().episode(slot);
}

void bind_batch(py::module_& m) {
  py::class_<BatchHandle>(m, "EpisodeBatch", R"doc(
N episodes stepped together on a pool of threads (the C++ EpisodeBatch); what
aif.vector.CollectReturnVectorEnv is built on.

    b = aif.EpisodeBatch(aif.Config(), aif.Scene.default(), seeds=range(8), threads=2)
    b.step()                       # every slot decides with the agent
    b.advance(64)                  # 64 such steps in one call (faster); b.finished: who ended
    b.step_primitives(actions)     # or takes primitive indices (N,) int32 ...
    b.step_commands(commands)      # ... or (v, omega) commands (N, 2) float64
    b.observation["rays"]          # (N, rays) read-only view of the batch's own buffer

A slot whose episode ends starts the next one (auto_reset "same_step", "next_step" or
"disabled") with the seed next_episode_seed(seed). The views (observation, ended_observation,
reward, terminated, ...) are the batch's memory, not copies: the next step or reset overwrites
them, and they keep the batch alive. Results are the same whatever `threads` is.)doc")
      .def(py::init([](const ConfigHandle* config, py::object scenes, const py::object& seed_list,
                       int threads, const std::string& auto_reset, bool calibrate, bool routines,
                       const std::string& rays, const std::map<std::string, double>& reward) {
             const std::vector<uint64_t> seeds = seed_values(seed_list, "EpisodeBatch: seeds");
             const ConfigHandle c = config ? *config : ConfigHandle{};
             validate_config(c.config, c.source);
             std::vector<SceneHandle> handles;
             if (scenes.is_none()) {
               handles.emplace_back();
             } else if (py::isinstance<SceneHandle>(scenes)) {
               handles.push_back(scenes.cast<SceneHandle>());
             } else {
               for (const py::handle s : scenes) handles.push_back(s.cast<SceneHandle>());
             }
             std::vector<Scene> list;
             for (const SceneHandle& s : handles) {
               validate_scene(s.scene, c.config, s.source);
               list.push_back(s.scene);
             }
             BatchOptions o;
             o.threads = threads;
             o.auto_reset = static_cast<AutoReset>(word_index(kAutoResetWords, auto_reset, "auto_reset"));
             o.calibrate = calibrate;
             o.routines = routines;
             o.rays = static_cast<BatchRays>(word_index(kBatchRaysWords, rays, "rays"));
             o.reward = reward_weights(reward, "EpisodeBatch");
             return std::make_unique<BatchHandle>(c.config, std::move(list), seeds, o);
           }),
           py::arg("config") = nullptr, py::arg("scenes") = py::none(), py::arg("seeds"),
           py::arg("threads") = 1, py::arg("auto_reset") = "same_step", py::arg("calibrate") = true,
           py::arg("routines") = true, py::arg("rays") = "current",
           py::arg("reward") = std::map<std::string, double>{},
           "config: aif.Config (default if None); scenes: an aif.Scene, a list of one per seed, or "
           "None (the default room); seeds: one per slot. ValueError for a bad config, scene or option.")
      .def("reset",
           [](py::object self, const py::object& seed_list, std::optional<std::vector<bool>> mask) {
             const std::vector<uint64_t> seeds = seed_values(seed_list, "EpisodeBatch.reset: seeds");
             auto& h = self.cast<BatchHandle&>();
             std::vector<uint8_t> m(h.batch().size(), 1);
             if (mask) {
               if (mask->size() != m.size())
                 throw InputError("EpisodeBatch.reset: mask: expected " + std::to_string(m.size()) +
                                  " flags, got " + std::to_string(mask->size()));
               for (size_t i = 0; i < m.size(); ++i) m[i] = (*mask)[i] ? 1 : 0;
             }
             h.busy("reset", [&] { h.batch().reset(seeds, m); });
           },
           py::arg("seeds"), py::arg("mask") = py::none(),
           "New episodes with these seeds (one per slot), or only where mask is true.")
      .def("step",
           [](py::object self) {
             auto& h = self.cast<BatchHandle&>();
             h.busy("step", [&] { h.batch().step(); });
           },
           "One step of every slot, each deciding with the agent (Episode.step).")
      .def("advance",
           [](py::object self, int steps) {
             auto& h = self.cast<BatchHandle&>();
             h.busy("advance", [&] { h.batch().advance(steps); });
           },
           py::arg("steps"),
           "steps x step() in one call, each slot taking its steps in a row on one thread: the same "
           "buffers afterwards as that many step() calls, faster (each episode stays in its core's "
           "cache, and the threads meet once). The episodes that ended on the way are in finished. "
           "ValueError for steps < 1 (TypeError for a number that is not an int of 32 bits).")
      .def_property_readonly("finished", [](py::object self) {
             handle(self).check_idle("finished");
             return finished_episodes(handle(self).batch());
           },
           "Every episode that ended during the last step(), step_primitives(), step_commands() or "
           "advance(), by slot and in order: dicts of slot, seed, steps, routine_steps, episode_return "
           "and summary (summary.json's dict).")
      .def("step_primitives",
           [](py::object self, py::array_t<int32_t, py::array::c_style | py::array::forcecast> a) {
             auto& h = self.cast<BatchHandle&>();
             const std::span<const int32_t> s(a.data(), static_cast<size_t>(a.size()));
             h.busy("step_primitives", [&] { h.batch().step_primitives(s); });
           },
           py::arg("primitives"),
           "One step of every slot with primitive primitives[i] (an index into primitive_names), "
           "as Episode.step_primitive. ValueError, before anything steps, for an index out of range.")
      .def("step_commands",
           [](py::object self, py::array_t<double, py::array::c_style | py::array::forcecast> a) {
             auto& h = self.cast<BatchHandle&>();
             const std::span<const double> s(a.data(), static_cast<size_t>(a.size()));
             h.busy("step_commands", [&] { h.batch().step_commands(s); });
           },
           py::arg("commands"),
           "One step of every slot with command (v, omega) = commands[i] ((N, 2) float64), as "
           "Episode.step_with. ValueError, before anything steps, for a number that is not finite.")
      .def("_run_steps",
           [](py::object self, int steps) {
             auto& h = self.cast<BatchHandle&>();
             double seconds = 0.0;
             h.busy("_run_steps", [&] {
               const auto t0 = std::chrono::steady_clock::now();
               for (int k = 0; k < steps; ++k) h.batch().step();
               seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
             });
             return seconds;
           },
           py::arg("steps"), "steps x step() in one C++ loop; its wall time (s), for benchmarks.")
      .def("ended_summary",
           [](py::object self, size_t i) { return ended_summary(handle(self).batch(), i); },
           py::arg("slot"), "summary.json's dict of the episode that ended in slot i in the last step.")
      .def("step_infos", [](py::object self) { return batch_infos(handle(self).batch()); },
           "The per-step infos of aif.vector (fresh arrays of seed, steps, routine_steps, routine, "
           "blocked, phase, primitive, each with its \"_key\" mask).")
      .def("step_returns", [](py::object self) { return batch_step_returns(handle(self).batch()); },
           "(rewards, terminated, truncated, infos) of the last step as aif.vector returns them: "
           "fresh arrays, the infos of step_infos and those of the episodes that ended.")
      .def("__len__", [](py::object self) { return handle(self).batch().size(); })
      .def_property_readonly("size", [](py::object self) { return handle(self).batch().size(); })
      .def_property_readonly("threads", [](py::object self) { return handle(self).batch().threads(); },
                             "The threads stepping the batch (the caller's included).")
      .def_property_readonly("ray_count", [](py::object self) { return handle(self).batch().ray_count(); })
      .def_property_readonly("primitive_names",
                             [](py::object self) { return handle(self).batch().primitive_names(); })
      .def_property_readonly("phase_names", [](py::object) {
        std::vector<std::string> names(kPhaseNames.begin(), kPhaseNames.end());
        return names;
      }, "The names of the phase codes (steps.csv's).")
      .def_property_readonly("buffer_bytes", [](py::object self) { return handle(self).batch().buffer_bytes(); })
      .def_property_readonly("observation", [](py::object self) {
        const EpisodeBatch& b = handle(self).batch();
        return observation_views(b.observation(), b.size(), b.ray_count(), self);
      }, "The observation of every slot: a dict of read-only views goal_bearing (N, 1), "
         "goal_distance (N, 1), has_object (N, 1) int8, rays (N, R), velocities (N, 2), pose (N, 3).")
      .def_property_readonly("ended_observation", [](py::object self) {
        const EpisodeBatch& b = handle(self).batch();
        return observation_views(b.ended().observation, b.size(), b.ray_count(), self);
      }, "auto_reset same_step: the last observation of the episodes that ended in the last step "
         "(rows where ended).")
      .def_property_readonly("step_views", [](py::object self) {
        const EpisodeBatch& b = handle(self).batch();
        const BatchStep& s = b.last_step();
        return SlotViews(b.size(), self)
            .add("reward", s.reward).flag("terminated", s.terminated).flag("truncated", s.truncated)
            .add("phase", s.phase).add("primitive", s.primitive).flag("blocked", s.blocked)
            .flag("routine", s.routine).add("seed", s.seed).add("steps", s.steps)
            .add("routine_steps", s.routine_steps).add("episode_return", s.episode_return)
            .dict();
      }, "What the last step did in each slot (reward, terminated, truncated, phase, primitive, "
         "blocked, routine) and each slot's episode (seed, steps, routine_steps, episode_return).")
      .def_property_readonly("ended_views", [](py::object self) {
        const EpisodeBatch& b = handle(self).batch();
        const BatchEnded& e = b.ended();
        return SlotViews(b.size(), self)
            .flag("ended", e.ended).add("seed", e.seed).add("steps", e.steps)
            .add("routine_steps", e.routine_steps).add("episode_return", e.episode_return)
            .add("phase", e.phase).add("primitive", e.primitive).flag("blocked", e.blocked)
            .flag("routine", e.routine)
            .dict();
      }, "The episodes that ended in the last step: ended, and where it is true their seed, "
         "steps, routine_steps, episode_return and their last step's phase, primitive, blocked, routine.")
      .def(
          "_address",
          [](py::object self, const std::string& what) -> uintptr_t {
            const EpisodeBatch& b = handle(self).batch();
            const BatchObservation& o = b.observation();
            if (what == "rays") return reinterpret_cast<uintptr_t>(o.rays.data());
            if (what == "goal_bearing") return reinterpret_cast<uintptr_t>(o.goal_bearing.data());
            if (what == "goal_distance") return reinterpret_cast<uintptr_t>(o.goal_distance.data());
            if (what == "has_object") return reinterpret_cast<uintptr_t>(o.has_object.data());
            if (what == "velocities") return reinterpret_cast<uintptr_t>(o.velocities.data());
            if (what == "pose") return reinterpret_cast<uintptr_t>(o.pose.data());
            if (what == "reward") return reinterpret_cast<uintptr_t>(b.last_step().reward.data());
            throw py::key_error(what);
          },
          py::arg("what"), "Address of a C++ buffer (for zero-copy checks).")
      .def("__repr__", [](py::object self) {
        const EpisodeBatch& b = handle(self).batch();
        return "<aif.EpisodeBatch " + std::to_string(b.size()) + " slots, " + std::to_string(b.threads()) +
               " threads>";
      });
  m.def("next_episode_seed", &next_episode_seed, py::arg("seed"),
        "The seed of the episode a batch slot starts after the one with `seed` ended.");
}

}  // namespace aif::py_bindings
