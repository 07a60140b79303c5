// aif._aif: the compiled half of the Python package `aif`. Everything here is a thin front end
// on libaif; bad input (config, scene, primitive names) is the library's InputError with its
// one-line message, raised as ValueError; a failure of the system while writing (IoError: a
// full disk) is raised as OSError.
#include <pybind11/stl.h>

#include "aif/error.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

py::array readonly_view(const double* data, std::vector<py::ssize_t> shape,
                        std::vector<py::ssize_t> strides, py::handle base) {
  py::array a(py::dtype::of<double>(), std::move(shape), std::move(strides), data, base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

py::array readonly_vector(const double* data, size_t n, py::handle base) {
  return readonly_view(data, {static_cast<py::ssize_t>(n)},
                       {static_cast<py::ssize_t>(sizeof(double))}, base);
}

py::array readonly_matrix(const double* data, size_t rows, size_t cols, py::handle base) {
  const auto d = static_cast<py::ssize_t>(sizeof(double));
  return readonly_view(data, {static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)},
                       {static_cast<py::ssize_t>(cols) * d, d}, base);
}

py::object json_to_python(const nlohmann::ordered_json& j) {
  using T = nlohmann::ordered_json::value_t;
  switch (j.type()) {
    case T::null: return py::none();
    case T::boolean: return py::bool_(j.get<bool>());
    case T::number_integer: return py::int_(j.get<long long>());
    case T::number_unsigned: return py::int_(j.get<unsigned long long>());
    case T::number_float: return py::float_(j.get<double>());
    case T::string: return py::str(j.get<std::string>());
    case T::array: {
      py::list l;
      for (const auto& e : j) l.append(json_to_python(e));
      return l;
    }
    case T::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = json_to_python(v);
      return d;
    }
    default: return py::none();
  }
}

}  // namespace aif::py_bindings

PYBIND11_MODULE(_aif, m) {
  namespace ab = aif::py_bindings;
  m.doc() = "aif: the hybrid active-inference robot (C++/Bullet) driven from Python";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const aif::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const aif::IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());  // a full disk, an I/O error
    }
  });
  ab::bind_config(m);
  ab::bind_scene(m);
  ab::bind_state(m);
  ab::bind_planner(m);
  ab::bind_episode(m);
  ab::bind_batch(m);
  ab::bind_collect_return(m);
#ifdef AIF_PY_WITH_RENDER
  ab::bind_render(m);
#endif
}
