// The per-episode data types as Python classes: plant state, command, motion parameters, the
// step record, the observation and the belief (its maps as read-only 2-D NumPy views).
#include <pybind11/stl.h>

#include <cstdint>

#include "aif/belief.hpp"
#include "aif/episode.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

static_assert(sizeof(PlanarState) == 5 * sizeof(double), "PlanarState is viewed as 5 doubles");
static_assert(sizeof(MotionParams) == 5 * sizeof(double), "MotionParams is viewed as 5 doubles");

// A belief map, row-major j * nx + i, as an (ny, nx) array: m[j, i] is cell (i, j) (x = column).
py::array grid_view(const std::vector<double>& map, const GridGeometry& g, py::handle base) {
  return readonly_matrix(map.data(), static_cast<size_t>(g.ny), static_cast<size_t>(g.nx), base);
}

std::string state_repr(const PlanarState& s) {
  return "PlanarState(x=" + py::repr(py::float_(s.x)).cast<std::string>() +
         ", y=" + py::repr(py::float_(s.y)).cast<std::string>() +
         ", theta=" + py::repr(py::float_(s.theta)).cast<std::string>() +
         ", v=" + py::repr(py::float_(s.v)).cast<std::string>() +
         ", omega=" + py::repr(py::float_(s.omega)).cast<std::string>() + ")";
}

}  // namespace

void bind_state(py::module_& m) {
  m.attr("STATE_FIELDS") = py::make_tuple("x", "y", "theta", "v", "omega");
  m.attr("MODEL_FIELDS") = py::make_tuple("a_v", "b_v", "a_w", "b_w", "d_turn");

  py::class_<PlanarState>(m, "PlanarState", "s = [x, y, theta, v, omega] (m, m, rad, m/s, rad/s).")
      .def(py::init<>())
      .def(py::init([](double x, double y, double theta, double v, double omega) {
             return PlanarState{x, y, theta, v, omega};
           }),
           py::arg("x"), py::arg("y"), py::arg("theta"), py::arg("v") = 0.0,
           py::arg("omega") = 0.0)
      .def_readwrite("x", &PlanarState::x)
      .def_readwrite("y", &PlanarState::y)
      .def_readwrite("theta", &PlanarState::theta)
      .def_readwrite("v", &PlanarState::v)
      .def_readwrite("omega", &PlanarState::omega)
      .def("to_tuple", [](const PlanarState& s) { return py::make_tuple(s.x, s.y, s.theta, s.v, s.omega); })
      .def("__repr__", &state_repr);

  py::class_<Command>(m, "Command", "u = [v_cmd, omega_cmd] (unitless, clipped by the plant).")
      .def(py::init([](double v, double omega) { return Command{v, omega}; }), py::arg("v") = 0.0,
           py::arg("omega") = 0.0)
      .def_readwrite("v", &Command::v)
      .def_readwrite("omega", &Command::omega)
      .def("to_tuple", [](const Command& c) { return py::make_tuple(c.v, c.omega); })
      .def("__repr__", [](const Command& c) {
        return "Command(v=" + py::repr(py::float_(c.v)).cast<std::string>() +
               ", omega=" + py::repr(py::float_(c.omega)).cast<std::string>() + ")";
      });

  py::class_<MotionParams>(m, "MotionParams", "The five motion parameters (plant or learned model).")
      .def(py::init<>())
      .def_readwrite("a_v", &MotionParams::a_v)
      .def_readwrite("b_v", &MotionParams::b_v)
      .def_readwrite("a_w", &MotionParams::a_w)
      .def_readwrite("b_w", &MotionParams::b_w)
      .def_readwrite("d_turn", &MotionParams::d_turn)
      .def("to_dict", [](const MotionParams& p) {
        return py::dict(py::arg("a_v") = p.a_v, py::arg("b_v") = p.b_v, py::arg("a_w") = p.a_w,
                        py::arg("b_w") = p.b_w, py::arg("d_turn") = p.d_turn);
      })
      .def("__repr__", [](const MotionParams& p) {
        return "MotionParams(" + py::repr(py::float_(p.a_v)).cast<std::string>() + ", " +
               py::repr(py::float_(p.b_v)).cast<std::string>() + ", " +
               py::repr(py::float_(p.a_w)).cast<std::string>() + ", " +
               py::repr(py::float_(p.b_w)).cast<std::string>() + ", " +
               py::repr(py::float_(p.d_turn)).cast<std::string>() + ")";
      });

  py::class_<StepRecord>(m, "StepRecord", R"doc(
What happened in one control step (one row of steps.csv; a copy, safe to keep).
state is the plant state at the start of the step, command the clipped command applied,
policy the chosen primitive or "<routine>:<stage>" (or "external" for step_with).)doc")
      .def_readonly("step", &StepRecord::step)
      .def_readonly("t", &StepRecord::t)
      .def_property_readonly("phase", [](const StepRecord& r) { return std::string(to_string(r.phase)); })
      .def_readonly("state", &StepRecord::state)
      .def_readonly("command", &StepRecord::command)
      .def_readonly("blocked", &StepRecord::blocked)
      .def_readonly("policy", &StepRecord::policy)
      .def_readonly("routine", &StepRecord::routine,
                    "A scripted routine (grasp, post-pickup, escape) acted this step, instead of the "
                    "controller or the caller's action.")
      .def_readonly("has_object", &StepRecord::has_object)
      .def_property_readonly("goal", [](const StepRecord& r) { return py::make_tuple(r.goal.x, r.goal.y); })
      .def_readonly("goal_distance", &StepRecord::goal_distance)
      .def_readonly("goal_bearing", &StepRecord::goal_bearing)
      .def_readonly("min_ray", &StepRecord::min_ray)
      .def_readonly("touch", &StepRecord::touch)
      .def_readonly("planned", &StepRecord::planned)
      .def_readonly("primitive", &StepRecord::primitive)
      .def_property_readonly("commitment", [](const StepRecord& r) { return std::string(to_string(r.commitment)); })
      .def_readonly("voice_terms", &StepRecord::voice_terms,
                    "Weighted terms of the chosen primitive, one per voice (empty for a routine).")
      .def_readonly("total", &StepRecord::total)
      .def_readonly("policy_entropy", &StepRecord::policy_entropy,
                    "Entropy of the policy posterior (nats) when planned with a precision, else nan.")
      .def_readonly("policy_logq", &StepRecord::policy_logq,
                    "ln q of the executed candidate when planned with a precision, else nan.")
      .def_readonly("model", &StepRecord::model, "The learned model after this step.")
      .def_readonly("object_entropy", &StepRecord::object_entropy,
                    "Entropy (bits) of the belief over the object's place after this step; 0 "
                    "when task.object_known gives the place.")
      .def("__repr__", [](const StepRecord& r) {
        return "<aif.StepRecord step " + std::to_string(r.step) + " " + to_string(r.phase) + " " + r.policy +
               (r.blocked ? " blocked>" : ">");
      });

  py::class_<Observation>(m, "Observation", "o_t of sec 5, as sensed at the start of the last step.")
      .def_property_readonly("ranges", [](py::object self) {
        const auto& o = self.cast<const Observation&>();
        return readonly_vector(o.ranges.data(), o.ranges.size(), self);
      })
      .def_readonly("min_range", &Observation::min_range)
      .def_readonly("touch", &Observation::touch)
      .def_readonly("goal_distance", &Observation::goal_distance)
      .def_readonly("goal_bearing", &Observation::goal_bearing)
      .def_readonly("v", &Observation::v)
      .def_readonly("omega", &Observation::omega);

  py::class_<Belief>(m, "Belief", R"doc(
The belief B_t of sec 6. The maps are read-only (ny, nx) float64 views of the C++ memory
(no copy): m[j, i] is cell (i, j), column i along x, row j along y (row 0 at y = 0; use
imshow(m, origin="lower")). They change in place as the episode steps.)doc")
      .def_property_readonly("occupancy", [](py::object self) {
        const auto& b = self.cast<const Belief&>();
        return grid_view(b.occupancy, b.grid, self);
      }, "P(i,j) = sigma(L(i,j)), sec 6.2.")
      .def_property_readonly("logodds", [](py::object self) {
        const auto& b = self.cast<const Belief&>();
        return grid_view(b.logodds, b.grid, self);
      }, "L(i,j), sec 6.2.")
      .def_property_readonly("uncertainty", [](py::object self) {
        const auto& b = self.cast<const Belief&>();
        return grid_view(b.uncertainty, b.grid, self);
      }, "U(i,j) in [0, 1], starts at 1, sec 6.3.")
      .def_property_readonly("visits", [](py::object self) {
        const auto& b = self.cast<const Belief&>();
        return grid_view(b.visits, b.grid, self);
      }, "V(i,j), decaying visit memory, sec 6.4.")
      .def_property_readonly("mu", [](py::object self) {
        const auto& b = self.cast<const Belief&>();
        return readonly_vector(&b.mu.x, 5, self);
      }, "Mean state [x, y, theta, v, omega] (view), sec 6.1.")
      .def_property_readonly("nx", [](const Belief& b) { return b.grid.nx; })
      .def_property_readonly("ny", [](const Belief& b) { return b.grid.ny; })
      .def_property_readonly("width", [](const Belief& b) { return b.grid.width; })
      .def_property_readonly("height", [](const Belief& b) { return b.grid.height; })
      .def_property_readonly("cell_size", [](const Belief& b) {
        return py::make_tuple(b.grid.cell_w(), b.grid.cell_h());
      })
      .def("cell", [](const Belief& b, double x, double y) {
        return py::make_tuple(b.grid.col(x), b.grid.row(y));
      }, py::arg("x"), py::arg("y"), "(i, j) of the cell holding (x, y), clamped into the grid.")
      .def("cell_center", [](const Belief& b, int i, int j) {
        return py::make_tuple(b.grid.center_x(i), b.grid.center_y(j));
      }, py::arg("i"), py::arg("j"));
}

}  // namespace aif::py_bindings
