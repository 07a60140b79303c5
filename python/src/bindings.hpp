// Shared pieces of the Python bindings (module aif._aif): the handles that carry a Config or a
// Scene together with the name its errors are reported under, and zero-copy NumPy views.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/config.hpp"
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
// A read-only (n,) view of n contiguous doubles.
py::array readonly_vector(const double* data, size_t n, py::handle base);
// A read-only (rows, cols) view of a row-major block.
py::array readonly_matrix(const double* data, size_t rows, size_t cols, py::handle base);

// JSON (summary.json's document) as plain Python objects, key order kept.
py::object json_to_python(const nlohmann::ordered_json& j);

void bind_config(py::module_& m);
void bind_scene(py::module_& m);
void bind_state(py::module_& m);
void bind_planner(py::module_& m);
void bind_episode(py::module_& m);

}  // namespace aif::py_bindings
