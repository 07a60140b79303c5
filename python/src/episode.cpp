// aif.Episode: one collect-and-return episode driven from Python. The loop, the checks, the logs
// and the outputs are the library's RecordedEpisode, the same as `aif run`'s, so the same config
// and seed give the same files from either side.
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "aif/config_io.hpp"
#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/object_belief.hpp"
#include "aif/outputs.hpp"
#include "aif/recorded_episode.hpp"
#include "aif/scene_io.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

// An aif.Episode: the library's RecordedEpisode (what `aif run` is), plus what only Python asks.
class EpisodeHandle {
 public:
  EpisodeHandle(const ConfigHandle* config, const SceneHandle* scene, uint64_t seed,
                bool log_steps, bool log_candidates)
      : EpisodeHandle(config ? *config : ConfigHandle{}, scene ? *scene : SceneHandle{}, seed,
                      RecordedEpisode::Options{log_steps, log_candidates}) {}
  EpisodeHandle(const ConfigHandle& c, const SceneHandle& s, uint64_t seed,
                RecordedEpisode::Options options)
      : run_(c.config, c.source, s.scene, s.source, seed, options) {}

  Episode& episode() { return run_.episode(); }
  const Episode& episode() const { return run_.episode(); }
  RecordedEpisode& recorded() { return run_; }
  const RecordedEpisode& recorded() const { return run_; }

  std::string reason() const { return run_.episode().reason(); }

  // The ranges the rays read from the current pose (a fresh ray test of the world that leaves the
  // belief alone: what the next step will sense first).
  py::array current_rays() const {
    const Episode& e = run_.episode();
    const RayFan& fan = e.ray_fan();
    py::array_t<double> out(static_cast<py::ssize_t>(fan.angles.size()));
    e.world().cast_fan(e.plant_state().pose(), fan, e.config().sensing.range,
                       std::span<double>(out.mutable_data(), fan.angles.size()));
    return out;
  }

 private:
  RecordedEpisode run_;
};

const Episode& ep(const py::object& self) { return self.cast<const EpisodeHandle&>().episode(); }

// The handle of `self`, for a call that reads the episode (summary, reason, ...): refused
// while another thread steps it (see Stepping).
const EpisodeHandle& reading(const py::object& self, const char* what) {
  const auto& h = self.cast<const EpisodeHandle&>();
  Stepping::check(h.episode().planner(), Stepping::Access::kRead, what);
  return h;
}

// Runs f(handle) as a step (or calibration) of the episode `self`: refused while it steps
// already, and with `self` as the owner that a Python voice's belief keeps alive.
template <class F>
decltype(auto) stepping(const py::object& self, const char* what, F&& f) {
  auto& h = self.cast<EpisodeHandle&>();
  const Stepping guard(h.episode().planner(), self, what);
  return f(h);
}

// A step of an episode that has ended would do nothing (Episode::step): say so instead.
void refuse_if_ended(const Episode& e, const char* what) {
  if (!e.done()) return;
  throw std::runtime_error(std::string("aif.") + what + ": the episode has ended (" + e.reason() +
                           ") after " + std::to_string(e.steps_taken()) +
                           " steps; make a new aif.Episode to run again");
}

// Calibration adapts the model before the first step, once (Episode::calibrate would quietly
// do nothing otherwise).
void refuse_late_calibration(const Episode& e) {
  refuse_if_ended(e, "Episode.calibrate");
  if (e.steps_taken() > 0) {
    throw std::runtime_error("aif.Episode.calibrate: the episode has taken " +
                             std::to_string(e.steps_taken()) +
                             " steps; calibrate before the first step (as aif run does)");
  }
  if (e.calibrated())
    throw std::runtime_error("aif.Episode.calibrate: the episode is calibrated already");
}

}  // namespace

void check_command(double v, double omega, const char* what) {
  for (const auto& [name, x] : {std::pair<const char*, double>{"v", v}, {"omega", omega}}) {
    if (!std::isfinite(x)) {
      throw InputError(std::string(what) + ": " + name + ": expected a finite number, got " +
                       py::repr(py::float_(x)).cast<std::string>());
    }
  }
}

namespace {

py::array grid_view(const py::object& self, std::vector<double> Belief::*map) {
  const Belief& b = ep(self).belief();
  return readonly_matrix((b.*map).data(), static_cast<size_t>(b.grid.ny),
                         static_cast<size_t>(b.grid.nx), self);
}

}  // namespace

const Episode& read_episode(const py::handle& episode, const char* what) {
  if (!py::isinstance<EpisodeHandle>(episode)) {
    throw py::type_error(std::string("aif.") + what + ": expected an aif.Episode, got " +
                         py::str(py::type::handle_of(episode).attr("__name__")).cast<std::string>());
  }
  const auto& h = episode.cast<const EpisodeHandle&>();
  Stepping::check(h.episode().planner(), Stepping::Access::kRead, what);
  return h.episode();
}

const StepRecord& step_episode(const py::handle& episode, const char* what,
                               const std::function<const StepRecord&(RecordedEpisode&)>& step) {
  if (!py::isinstance<EpisodeHandle>(episode)) {
    throw py::type_error(std::string("aif.") + what + ": expected an aif.Episode, got " +
                         py::str(py::type::handle_of(episode).attr("__name__")).cast<std::string>());
  }
  return stepping(py::reinterpret_borrow<py::object>(episode), what,
                  [&](EpisodeHandle& h) -> const StepRecord& {
                    refuse_if_ended(h.episode(), what);
                    return step(h.recorded());
                  });
}

void bind_episode(py::module_& m) {
  py::class_<EpisodeHandle>(m, "Episode", R"doc(
One collect-and-return episode (the loop of sec 14) in the Bullet world.

    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed=3)
    ep.run()                       # calibrates (if calibration.enabled) and steps until done
    ep.summary()                   # the dict of summary.json

or step by step: ep.calibrate(), then ep.step() (the agent decides), ep.step_with(v, omega)
or ep.step_primitive("pivot_left") (you decide; the grasp / post-pickup / escape routines
still take over when they trigger unless routines=False). step() does not calibrate: call
calibrate() first to match `aif run`.

occupancy, uncertainty, visits, logodds, object_belief (task.object_known false), rays,
plant_state and model are read-only NumPy views of the C++ memory (no copy) that change in
place as the episode steps; they keep the episode alive. With log=True / log_candidates=True the steps.csv / candidates.csv rows are
kept and write_outputs(dir) writes what `aif run --out dir` would.

A step that raises ends the episode with reason "error: <message>" (see step). One episode is
driven by one thread at a time: see run.)doc")
      .def(py::init([](const ConfigHandle* config, const SceneHandle* scene, const py::object& seed,
                       bool log, bool log_candidates) {
             return std::make_unique<EpisodeHandle>(config, scene, seed_value(seed, "Episode: seed"), log,
                                                    log_candidates);
           }),
           py::arg("config") = nullptr, py::arg("scene") = nullptr, py::arg("seed") = py::int_(0),
           py::arg("log") = false, py::arg("log_candidates") = false)
      .def("calibrate",
           [](py::object self) {
             stepping(self, "Episode.calibrate", [](EpisodeHandle& h) {
               refuse_late_calibration(h.episode());
               h.episode().calibrate();
             });
           },
           "Sec 7.2: adapts the model on short imagined rollouts checked against the world. Once, "
           "before the first step: RuntimeError after a step, a second time or after the end.")
      .def("step",
           [](py::object self) -> const StepRecord& {
             return stepping(self, "Episode.step", [](EpisodeHandle& h) -> const StepRecord& {
               refuse_if_ended(h.episode(), "Episode.step");
               return h.recorded().step();
             });
           },
           py::return_value_policy::copy, R"doc(
One control step decided by the agent; its StepRecord. Once done (success, the step cap, an
error), stepping again raises RuntimeError. A step that raises (a Python voice's exception, a
non-finite score) ends the episode: done becomes True, reason "error: <message>" (in summary()
too), and the exception propagates; later steps raise, so the half-done step is never applied
twice.)doc")
      .def(
          "step_with",
          [](py::object self, double v, double omega, bool routines) -> const StepRecord& {
            return stepping(self, "Episode.step_with", [&](EpisodeHandle& h) -> const StepRecord& {
              refuse_if_ended(h.episode(), "Episode.step_with");
              check_command(v, omega, "Episode.step_with");  // before the step: a refused command ends nothing
              return h.recorded().step_with(Command{v, omega}, routines);
            });
          },
          py::arg("v"), py::arg("omega"), py::arg("routines") = true, py::return_value_policy::copy,
          "One step with your command (clipped to plant.v_cmd_max / omega_cmd_max) through the same "
          "plant, Bullet world, sensing and belief. ValueError for a NaN or infinite v or omega "
          "(the episode goes on); RuntimeError once done.")
      .def(
          "step_primitive",
          [](py::object self, const std::string& name, bool routines) -> const StepRecord& {
            return stepping(self, "Episode.step_primitive", [&](EpisodeHandle& h) -> const StepRecord& {
              refuse_if_ended(h.episode(), "Episode.step_primitive");
              return h.recorded().step_primitive(plain_text(name, "Episode.step_primitive: name"), routines);
            });
          },
          py::arg("name"), py::arg("routines") = true, py::return_value_policy::copy,
          "One step with the named primitive; ValueError for an unknown name.")
      .def("run", [](py::object self) {
             stepping(self, "Episode.run", [](EpisodeHandle& h) {
               refuse_if_ended(h.episode(), "Episode.run");
               // Other threads may run Python (other episodes) meanwhile; Python voices take
               // the GIL back when called. The guard is released after the GIL is retaken.
               py::gil_scoped_release nogil;
               h.recorded().run();
             });
           }, R"doc(
Calibrates (if calibration.enabled and no step was taken) and steps until done (RuntimeError
if it is done already). Releases the GIL while it runs, so
episodes can run on several threads; the same episode cannot: while it steps, calling its
step*/run/calibrate, planner.add_voice, or (from another thread) summary(), reason, ... raises
RuntimeError. Views read from another thread meanwhile see values mid-update.)doc")
      .def("summary", [](py::object self) {
             const EpisodeHandle& h = reading(self, "Episode.summary");
             return json_to_python(summary_to_json(h.episode().summary(), h.recorded().wall_time()));
           }, "The dict of summary.json (wall_time_s from construction to the end).")
      .def("write_outputs",
           [](py::object self, const std::string& dir) {
             const EpisodeHandle& h = reading(self, "Episode.write_outputs");
             // Checked before anything is written: without a log there is no steps.csv and no
             // figure, so the folder would not be what `aif run` writes.
             if (!h.recorded().logging()) {
               throw std::runtime_error(
                   "aif.Episode.write_outputs: the episode was made without a log (log=False, "
                   "log_candidates=False), so it has no steps.csv and no figures to write; make it "
                   "with aif.Episode(..., log=True)");
             }
             h.recorded().write(plain_text(dir, "Episode.write_outputs: out"), "write_outputs");
           },
           py::arg("out"), R"doc(
Writes what `aif run --out` writes (candidates.csv only with log_candidates=True) into the
folder `out`, all files together or none: into a temporary folder beside it, renamed into
place. A folder of an earlier run is replaced whole; a folder holding other files raises
ValueError, as does a bad path; a full disk raises OSError, and nothing is left. RuntimeError,
writing nothing, for an episode made with neither log=True nor log_candidates=True.)doc")
      .def("current_rays",
           [](py::object self) { return reading(self, "Episode.current_rays").current_rays(); },
           "Fresh ranges from the current pose (copy); the belief is not touched.")
      .def_property_readonly("done", [](py::object self) {
        return reading(self, "Episode.done").episode().done();
      })
      .def_property_readonly("success", [](py::object self) {
        return reading(self, "Episode.success").episode().success();
      })
      .def_property_readonly("reason", [](py::object self) {
        return reading(self, "Episode.reason").reason();
      }, "running | success | step_cap | error: <message> (a step raised)")
      .def_property_readonly("steps", [](py::object self) {
        return reading(self, "Episode.steps").episode().steps_taken();
      })
      .def_property_readonly("has_object", [](py::object self) {
        return reading(self, "Episode.has_object").episode().has_object();
      })
      .def_property_readonly("goal", [](py::object self) {
        const Vec2 g = reading(self, "Episode.goal").episode().goal();
        return py::make_tuple(g.x, g.y);
      }, "The object while seeking, home once it is held (sec 13).")
      .def_property_readonly("home", [](const EpisodeHandle& h) {
        const Vec2 g = h.episode().home();
        return py::make_tuple(g.x, g.y);
      })
      .def_property_readonly("dt", [](const EpisodeHandle& h) { return h.episode().config().world.dt; })
      .def_property_readonly("plant_state", [](py::object self) {
        return readonly_vector(&ep(self).plant_state().x, 5, self);
      }, "[x, y, theta, v, omega] of the plant (view; aif.STATE_FIELDS).")
      .def_property_readonly("model", [](py::object self) {
        return readonly_vector(&ep(self).model().a_v, 5, self);
      }, "The learned model [a_v, b_v, a_w, b_w, d_turn] (view; aif.MODEL_FIELDS).")
      .def_property_readonly("plant_params", [](py::object self) {
        return reading(self, "Episode.plant_params").episode().plant_params();
      }, "The true plant's parameters now (a copy): config plant.params until a faults.plant_change.")
      .def_property_readonly("occupancy", [](py::object self) { return grid_view(self, &Belief::occupancy); },
                             "(ny, nx) view: P(i,j) at [j, i].")
      .def_property_readonly("uncertainty", [](py::object self) { return grid_view(self, &Belief::uncertainty); },
                             "(ny, nx) view: U(i,j) at [j, i].")
      .def_property_readonly("visits", [](py::object self) { return grid_view(self, &Belief::visits); },
                             "(ny, nx) view: V(i,j) at [j, i].")
      .def_property_readonly("logodds", [](py::object self) { return grid_view(self, &Belief::logodds); },
                             "(ny, nx) view: L(i,j) at [j, i].")
      .def_property_readonly("object_belief", [](py::object self) -> py::object {
        const ObjectBelief* belief = ep(self).object_belief();
        if (!belief) return py::none();
        const ObjectBelief& b = *belief;
        return readonly_matrix(b.probability.data(), static_cast<size_t>(b.grid.ny),
                               static_cast<size_t>(b.grid.nx), self);
      }, "(ny, nx) view with task.object_known false: P(the object lies in cell (i, j)) at [j, i], "
         "summing to 1 (docs/object-search.md); None when the object's place is given.")
      .def_property_readonly("object_entropy", [](py::object self) {
        const ObjectBelief* belief = reading(self, "Episode.object_entropy").episode().object_belief();
        return belief ? belief->entropy_bits : 0.0;
      }, "Entropy (bits) of object_belief now; 0 when the object's place is given.")
      .def_property_readonly("rays", [](py::object self) {
        const Observation& o = ep(self).observation();
        return readonly_vector(o.ranges.data(), o.ranges.size(), self);
      }, "Ranges sensed at the start of the last step (view, one per ray).")
      .def_property_readonly("ray_angles", [](py::object self) {
        const std::vector<double>& a = ep(self).ray_angles();
        return readonly_vector(a.data(), a.size(), self);
      }, "Ray angles relative to the heading (rad, view).")
      .def_property_readonly("belief", [](EpisodeHandle& h) -> const Belief& { return h.episode().belief(); },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("observation",
                             [](EpisodeHandle& h) -> const Observation& { return h.episode().observation(); },
                             py::return_value_policy::reference_internal)
      .def_property_readonly("planner", [](EpisodeHandle& h) -> Planner& { return h.episode().planner(); },
                             py::return_value_policy::reference_internal)
      .def(
          "_address",
          [](const py::object& self, const std::string& what) -> uintptr_t {
            const Episode& e = ep(self);
            const Belief& b = e.belief();
            const Evaluation& ev = e.planner().last_evaluation();
            if (what == "occupancy") return reinterpret_cast<uintptr_t>(b.occupancy.data());
            if (what == "uncertainty") return reinterpret_cast<uintptr_t>(b.uncertainty.data());
            if (what == "visits") return reinterpret_cast<uintptr_t>(b.visits.data());
            if (what == "logodds") return reinterpret_cast<uintptr_t>(b.logodds.data());
            if (what == "object_belief" && e.object_belief())
              return reinterpret_cast<uintptr_t>(e.object_belief()->probability.data());
            if (what == "rays") return reinterpret_cast<uintptr_t>(e.observation().ranges.data());
            if (what == "plant_state") return reinterpret_cast<uintptr_t>(&e.plant_state());
            if (what == "model") return reinterpret_cast<uintptr_t>(&e.model());
            if (what == "raw_scores") return reinterpret_cast<uintptr_t>(ev.raw_scores.data());
            if (what == "weighted_scores") return reinterpret_cast<uintptr_t>(ev.weighted_scores.data());
            throw py::key_error(what);
          },
          py::arg("what"), "Address of a C++ buffer (for zero-copy checks).")
      .def("__repr__", [](py::object self) {
        const auto& h = self.cast<const EpisodeHandle&>();
        try {
          Stepping::check(h.episode().planner(), Stepping::Access::kRead, "Episode.__repr__");
        } catch (const std::runtime_error&) {
          return std::string("<aif.Episode stepping on another thread>");  // repr must not raise
        }
        return "<aif.Episode step " + std::to_string(h.episode().steps_taken()) + " " + h.reason() + ">";
      });
}

}  // namespace aif::py_bindings
