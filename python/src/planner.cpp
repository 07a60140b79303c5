// The planner from Python: its voices (reweight, switch off, add one written in Python), the
// last planning step's candidates x voices scores as zero-copy views, and PyVoice, a Voice whose
// score is a Python callable. A Python voice takes part in the sum like the built-in five, so
// its scores land in Evaluation and from there in candidates.csv and the viewer.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/config_io.hpp"
#include "aif/planner.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

// One candidate as a Python voice sees it: a copy (five states and a command), so a voice may
// keep it; the planner reuses its own rollouts at the next planning step.
struct RolloutView {
  std::vector<PlanarState> states;
  Command command;
  int primitive = -1;
  std::string name;  // empty if the index is outside the library (not done by the planner)
};

// The rest of the planning context, for callables that take a third argument: copies of the
// few values it has (the PlanningContext itself is a local of the planning step).
struct ContextView {
  Vec2 goal;
  std::vector<double> rays;
  double min_ray = 0.0;
  bool touch = false;
  double goal_distance = 0.0;
  double goal_bearing = 0.0;
  int blocked_direction = 0;

  static ContextView of(const PlanningContext& c) {
    const Observation& o = c.observation;
    return {c.goal, o.ranges, o.min_range, o.touch, o.goal_distance, o.goal_bearing,
            c.blocked_direction};
  }
};

// How many positional arguments `fn` accepts (3 or more: it also gets the context).
int positional_arity(const py::object& fn) {
  try {
    const py::object inspect = py::module_::import("inspect");
    const py::object params = inspect.attr("signature")(fn).attr("parameters").attr("values")();
    const py::object positional_kinds = py::make_tuple(
        inspect.attr("Parameter").attr("POSITIONAL_ONLY"),
        inspect.attr("Parameter").attr("POSITIONAL_OR_KEYWORD"));
    const py::object var_positional = inspect.attr("Parameter").attr("VAR_POSITIONAL");
    int n = 0;
    for (const py::handle p : params) {
      const py::object kind = p.attr("kind");
      if (kind.equal(var_positional)) return 1 << 20;
      if (positional_kinds.contains(kind)) ++n;
    }
    return n;
  } catch (const py::error_already_set&) {
    return 2;  // builtins without a signature: (rollout, belief)
  }
}

constexpr double kMaxScore = 1e300;  // |score| a Python voice may return

// Its weight and switch live in its VoiceParams block, like a built-in voice's in its config block.
class PyVoice final : public ParamVoice<VoiceParams> {
 public:
  PyVoice(std::string name, double weight, bool enabled, py::object fn, const Planner* planner)
      : ParamVoice(std::move(name), VoiceParams{enabled, weight}), fn_(std::move(fn)), planner_(planner) {
    with_context_ = positional_arity(fn_) >= 3;
    if (py::hasattr(fn_, "prepare")) prepare_ = fn_.attr("prepare");
    if (py::hasattr(fn_, "vetoes")) vetoes_ = fn_.attr("vetoes");
  }

  ~PyVoice() override {
    if (!Py_IsInitialized()) {  // interpreter gone: nothing left to release
      fn_.release();
      prepare_.release();
      vetoes_.release();
      context_.release();
      return;
    }
    py::gil_scoped_acquire gil;
    fn_ = py::object();
    prepare_ = py::object();
    vetoes_ = py::object();
    context_ = py::object();
  }

  const py::object& fn() const { return fn_; }

  void prepare(const PlanningContext& ctx) override {
    py::gil_scoped_acquire gil;
    context_ = py::cast(ContextView::of(ctx));
    if (prepare_) prepare_(belief(ctx), context_);
  }

  double score(const Rollout& r, const PlanningContext& ctx) const override {
    py::gil_scoped_acquire gil;
    if (!context_) context_ = py::cast(ContextView::of(ctx));  // score without prepare
    const auto k = static_cast<size_t>(r.primitive);
    const std::string name = k < planner_->primitives().size() ? planner_->primitives()[k].name : "";
    py::object view = py::cast(RolloutView{r.states, r.command, r.primitive, name});
    py::object result = with_context_ ? fn_(view, belief(ctx), context_) : fn_(view, belief(ctx));
    return checked_score(result, name);
  }

  bool vetoes(double raw_score) const override {
    if (!vetoes_) return false;
    py::gil_scoped_acquire gil;
    return py::bool_(vetoes_(raw_score)).cast<bool>();
  }

 private:
  // The episode's belief, tied to the aif.Episode that steps (keep_alive): a voice that keeps
  // it, or a view of its maps, keeps the episode alive instead of reading freed memory. Not
  // cached here: the voice lives inside the episode, so holding it would be a cycle through
  // C++ that Python's garbage collector cannot see.
  py::object belief(const PlanningContext& ctx) const {
    const py::handle owner = Stepping::owner(*planner_);
    if (!owner) throw std::runtime_error("voice \"" + this->name() + "\": called outside a step of its aif.Episode");
    return py::cast(&ctx.belief, py::return_value_policy::reference_internal, owner);
  }

  // A score the planner can sum: a finite float. None, a string or a NaN would otherwise
  // surface as an anonymous cast error or silently decide the argmin.
  double checked_score(const py::object& result, const std::string& primitive) const {
    const std::string where = "voice \"" + this->name() + "\" returned " +
                              py::repr(result).cast<std::string>() + " for primitive \"" +
                              primitive + "\"";
    double s = 0.0;
    try {
      s = result.cast<double>();
    } catch (const py::cast_error&) {
      throw py::type_error(where + "; expected a float");
    }
    if (!std::isfinite(s)) throw py::value_error(where + "; expected a finite float");
    // Weights reach 100 and the other voices add theirs: a larger score would overflow the
    // total J to inf (or drown every other voice) without an error.
    if (std::abs(s) > kMaxScore)
      throw py::value_error(where + "; expected a float of magnitude at most 1e+300");
    return s;
  }

  py::object fn_, prepare_, vetoes_;
  const Planner* planner_;
  bool with_context_ = false;
  mutable py::object context_;  // this planning step's ContextView (copies only)
};

py::array states_view(const std::vector<PlanarState>& states, py::handle base) {
  return readonly_matrix(&states.data()->x, states.size(), 5, base);
}

py::array poses_view(const std::vector<PlanarState>& states, py::handle base) {
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return readonly_view(&states.data()->x, {static_cast<py::ssize_t>(states.size()), 3},
                       {5 * d, d}, base);
}

py::list names_of_voices(const Planner& p) {
  py::list l;
  for (const auto& v : p.voices()) l.append(v->name());
  return l;
}

py::list names_of_primitives(const Planner& p) {
  py::list l;
  for (const auto& q : p.primitives()) l.append(q.name);
  return l;
}

}  // namespace

void bind_planner(py::module_& m) {
  py::class_<RolloutView>(m, "Rollout", R"doc(
One candidate's imagined future under the learned model (sec 8), as a Python voice receives it.
states: (H, 5) [x, y, theta, v, omega] for h = 1..H; poses: (H, 3) [x, y, theta] (same memory);
command: (v_cmd, omega_cmd), held over the horizon. A copy of the planner's rollout (a few
numbers), so it stays valid after the call; the arrays are read-only views of that copy.)doc")
      .def_property_readonly("states", [](py::object self) {
        return states_view(self.cast<const RolloutView&>().states, self);
      })
      .def_property_readonly("poses", [](py::object self) {
        return poses_view(self.cast<const RolloutView&>().states, self);
      })
      .def_property_readonly("command", [](const RolloutView& r) {
        py::array_t<double> a(2);
        a.mutable_at(0) = r.command.v;
        a.mutable_at(1) = r.command.omega;
        return a;
      })
      .def_property_readonly("v_cmd", [](const RolloutView& r) { return r.command.v; })
      .def_property_readonly("omega_cmd", [](const RolloutView& r) { return r.command.omega; })
      .def_property_readonly("primitive", [](const RolloutView& r) { return r.primitive; },
                             "Index of the candidate in the policy library.")
      .def_property_readonly("name", [](const RolloutView& r) { return r.name; },
                             "The primitive's name (forward, slow_forward, ..., reverse).")
      .def_property_readonly("horizon", [](const RolloutView& r) { return r.states.size(); })
      .def("__repr__", [](const RolloutView& r) {
        return "<aif.Rollout " + (r.name.empty() ? std::string("?") : r.name) + ">";
      });

  py::class_<ContextView>(m, "PlanningContext", R"doc(
The rest of what a voice may read at one planning step (passed as the third argument to a
callable that takes three, and to prepare()). Copies of that step's values, safe to keep.)doc")
      .def_property_readonly("goal", [](const ContextView& c) { return py::make_tuple(c.goal.x, c.goal.y); })
      .def_property_readonly("rays", [](py::object self) {
        const std::vector<double>& r = self.cast<const ContextView&>().rays;
        return readonly_vector(r.data(), r.size(), self);
      })
      .def_readonly("min_ray", &ContextView::min_ray)
      .def_readonly("touch", &ContextView::touch)
      .def_readonly("goal_distance", &ContextView::goal_distance)
      .def_readonly("goal_bearing", &ContextView::goal_bearing)
      .def_readonly("blocked_direction", &ContextView::blocked_direction,
                    "+1 / -1 when the plant blocked the last step driving forward / back, else 0.");

  py::class_<Voice, std::unique_ptr<Voice, py::nodelete>>(m, "Voice", R"doc(
One term of the polyphonic objective J = sum_m w_m J_m (sec 9). Owned by the planner.)doc")
      .def_property_readonly("name", &Voice::name)
      .def_property("weight", &Voice::weight,
                    [](Voice& v, double w) {
                      // Not while its planner steps (from another thread: run() releases the GIL).
                      Stepping::check_voice(v, "Voice.weight");
                      // The config's range (as --set voices.<name>.weight=... checks it).
                      check_voice_weight(v.name(), w);
                      v.set_weight(w);
                    },
                    "The weight w_m: for a built-in voice a number in the range of "
                    "voices.<name>.weight, for a Python voice a finite number >= 0 (ValueError "
                    "otherwise).")
      .def_property("enabled", &Voice::enabled,
                    [](Voice& v, bool on) {
                      Stepping::check_voice(v, "Voice.enabled");
                      v.set_enabled(on);
                    })
      .def("vetoes", &Voice::vetoes, py::arg("score"),
           "True when this raw score makes a candidate unacceptable (safety: above "
           "commitment.unsafe_safety, or NaN).")
      .def_property_readonly("is_python", [](const Voice& v) { return dynamic_cast<const PyVoice*>(&v) != nullptr; })
      .def_property_readonly("fn", [](const Voice& v) -> py::object {
        const auto* p = dynamic_cast<const PyVoice*>(&v);
        return p ? p->fn() : py::object(py::none());
      }, "The Python callable of a Python voice (None for a built-in one).")
      .def("__repr__", [](const Voice& v) {
        return "<aif.Voice " + v.name() + " weight " + py::repr(py::float_(v.weight())).cast<std::string>() +
               (v.enabled() ? "" : " disabled") + ">";
      });

  py::class_<Evaluation>(m, "Evaluation", R"doc(
Scores of the last planning step, candidates x voices (9 x 5 with the built-in voices):
raw[k, m] = J_m(pi_k), weighted[k, m] = w_m J_m(pi_k) (0 for a disabled voice),
total[k] = sum_m weighted[k, m] (+inf where that is not finite), vetoed[k] (a list: some
enabled voice, such as safety above commitment.unsafe_safety, vetoes k). Read-only views of the
planner's memory (no copy), updated in place at every planning step. Adding a voice changes
the shape: views taken before keep the old scores, frozen (never freed memory), and the
evaluation is empty (0 x 0) until the next planning step; re-read the views then.)doc")
      .def_readonly("candidates", &Evaluation::candidates)
      .def_readonly("voices", &Evaluation::voices)
      .def_readonly("best", &Evaluation::best, "argmin total (commitment may keep another one).")
      .def_property_readonly("raw", [](py::object self) {
        const auto& e = self.cast<const Evaluation&>();
        return readonly_matrix(e.raw_scores.data(), e.candidates, e.voices, self);
      })
      .def_property_readonly("weighted", [](py::object self) {
        const auto& e = self.cast<const Evaluation&>();
        return readonly_matrix(e.weighted_scores.data(), e.candidates, e.voices, self);
      })
      .def_property_readonly("total", [](py::object self) {
        const auto& e = self.cast<const Evaluation&>();
        return readonly_vector(e.total.data(), e.candidates, self);
      })
      .def_property_readonly("vetoed", [](const Evaluation& e) {
        py::list l;
        for (const uint8_t v : e.vetoed) l.append(py::bool_(v != 0));
        return l;
      }, "Per candidate: some enabled voice vetoes it (commitment drops a vetoed primitive).")
      .def_property_readonly("q", [](py::object self) {
        const auto& e = self.cast<const Evaluation&>();
        return readonly_vector(e.q.data(), e.q.size(), self);
      }, "The policy posterior softmax(-precision * total), (candidates,) view; empty (0,) when "
         "planner.precision is null.")
      .def_property_readonly("log_q", [](py::object self) {
        const auto& e = self.cast<const Evaluation&>();
        return readonly_vector(e.log_q.data(), e.log_q.size(), self);
      }, "ln q, (candidates,) view; exact where q underflows to 0.")
      .def_readonly("entropy", &Evaluation::entropy, "-sum q ln q (nats); nan without a posterior.");

  py::class_<Planner>(m, "Planner", R"doc(
Policy selection (sec 9): every primitive rolled out H steps under the learned model and scored
by every voice. Reach it as episode.planner.)doc")
      .def(
          "add_voice",
          [](Planner& p, const std::string& name, double weight, py::object fn, bool enabled) -> Voice& {
            // Adding while the planner iterates its voices would invalidate that iteration.
            Stepping::check(p, Stepping::Access::kChange, "Planner.add_voice");
            plain_text(name, "add_voice: name");
            if (name.empty() || name.find_first_of(",\n\r\" ") != std::string::npos)
              throw py::value_error("add_voice: name \"" + name +
                                    "\": expected a non-empty name without spaces, commas or quotes");
            if (p.find_voice(name))
              throw py::value_error("add_voice: name \"" + name + "\": a voice of that name exists");
            if (!PyCallable_Check(fn.ptr()))
              throw py::type_error("add_voice: fn must be callable as fn(rollout, belief[, context])");
            check_voice_weight(name, weight, "add_voice");  // finite, >= 0
            auto voice = std::make_unique<PyVoice>(name, weight, enabled, std::move(fn), &p);
            Voice& ref = *voice;
            p.add_voice(std::move(voice));
            return ref;
          },
          py::arg("name"), py::arg("weight"), py::arg("fn"), py::arg("enabled") = true,
          py::return_value_policy::reference_internal, R"doc(
Adds a voice written in Python: fn(rollout, belief) -> float (lower is better) is called for
every candidate at every planning step and enters J with `weight`, like the built-in voices.
The planner asks its voices in turn, each about all candidates (in the library's order) before
the next voice: a voice's calls come together, after every earlier voice's.
fn may take a third argument, the PlanningContext (goal, rays, ...); an object with a
prepare(belief, context) method has it called once per planning step first, and one with a
vetoes(score) -> bool method may veto a candidate (commitment then drops it, as it does one the
safety voice finds clearly unsafe). Add voices before
the first step when the episode logs steps or candidates (the CSV columns follow the voices),
and between steps (RuntimeError while the episode steps).

The rollout and context are copies, safe to keep. The belief is the episode's live one: it
and views of its maps keep the episode alive. A voice that keeps them in its own state makes
a reference cycle through C++ that the garbage collector cannot break (the episode then lives
as long as the voice): copy what you keep. fn must return a finite float of magnitude at most
1e300: NaN, inf or a larger number raises ValueError, a non-number TypeError, both naming the
voice and the primitive; like any exception from fn they end the episode (reason "error: ...",
see Episode.step). `weight` must be a finite number >= 0, or ValueError.)doc")
      .def(
          "voice",
          [](Planner& p, const std::string& name) -> Voice& {
            Voice* v = p.find_voice(plain_text(name, "Planner.voice: name"));
            if (!v) throw py::key_error("no voice named \"" + name + "\"");
            return *v;
          },
          py::arg("name"), py::return_value_policy::reference_internal)
      .def_property_readonly(
          "voices",
          [](py::object self) {
            py::list l;
            for (const auto& v : self.cast<const Planner&>().voices())
              l.append(py::cast(v.get(), py::return_value_policy::reference_internal, self));
            return l;
          })
      .def_property_readonly("voice_names", [](const Planner& p) { return names_of_voices(p); })
      .def_property_readonly("primitive_names", [](const Planner& p) { return names_of_primitives(p); })
      .def_property_readonly(
          "primitives",
          [](const Planner& p) {
            py::list l;
            for (const auto& q : p.primitives()) l.append(py::make_tuple(q.name, q.command.v, q.command.omega));
            return l;
          },
          "(name, v_cmd, omega_cmd) per primitive, commands as clipped for the plant.")
      .def_property_readonly("last_evaluation", &Planner::last_evaluation,
                             py::return_value_policy::reference_internal)
      .def_property_readonly("raw_scores", [](py::object self) {
        const Evaluation& e = self.cast<const Planner&>().last_evaluation();
        return readonly_matrix(e.raw_scores.data(), e.candidates, e.voices, self);
      }, "Last planning step's raw voice scores, (candidates, voices) view.")
      .def_property_readonly("weighted_scores", [](py::object self) {
        const Evaluation& e = self.cast<const Planner&>().last_evaluation();
        return readonly_matrix(e.weighted_scores.data(), e.candidates, e.voices, self);
      }, "Last planning step's weighted voice scores, (candidates, voices) view.")
      .def_property_readonly("total_scores", [](py::object self) {
        const Evaluation& e = self.cast<const Planner&>().last_evaluation();
        return readonly_vector(e.total.data(), e.candidates, self);
      }, "Last planning step's J per candidate, (candidates,) view.")
      .def_property_readonly("policy_posterior", [](py::object self) {
        const Evaluation& e = self.cast<const Planner&>().last_evaluation();
        return readonly_vector(e.q.data(), e.q.size(), self);
      }, "Last planning step's policy posterior q per candidate, (candidates,) view; (0,) when "
         "planner.precision is null.")
      .def_property_readonly("precision", &Planner::precision,
                             "The policy precision beta (planner.precision), or None.")
      .def_property_readonly(
          "rollouts",
          [](py::object self) {
            py::list l;
            for (const Rollout& r : self.cast<const Planner&>().rollouts()) l.append(states_view(r.states, self));
            return l;
          },
          "Last planning step's predicted states per candidate, each an (H, 5) view.");
}

}  // namespace aif::py_bindings
