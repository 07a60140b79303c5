// aif.Config: the library's Config with its own reading and checking (config_io.hpp). A value
// set from Python is printed as the YAML text `--set key=value` would carry and goes through
// apply_config_override, so the checks and the messages are the CLI's.
#include <pybind11/stl.h>

#include <charconv>
#include <cmath>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "aif/config_io.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

std::string float_yaml(double x) {
  if (std::isnan(x)) return ".nan";
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return py::repr(py::float_(x)).cast<std::string>();  // shortest text that reads back exactly
}

}  // namespace

std::string yaml_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v) || py::type::of(v).attr("__name__").cast<std::string>() == "bool_")
    return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (PyIndex_Check(v.ptr())) return py::str(py::int_(py::reinterpret_borrow<py::object>(v))).cast<std::string>();
  if (PyFloat_Check(v.ptr()) || py::hasattr(v, "__float__")) return float_yaml(v.cast<double>());
  if (v.is_none()) return "null";
  if (py::isinstance<py::sequence>(v)) {
    std::string s = "[";
    bool first = true;
    for (const py::handle item : v) {
      if (!first) s += ", ";
      first = false;
      s += yaml_text(item);
    }
    return s + "]";
  }
  throw py::type_error("Config.set: cannot express a " +
                       py::type::of(v).attr("__name__").cast<std::string>() + " as a config value");
}

namespace {

bool whole_match_double(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool whole_match_int(const std::string& s, long long& out) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

// The printed config (config_to_yaml) back as Python objects: bool, int, float, str, list.
py::object yaml_to_python(const YAML::Node& n) {
  if (n.IsMap()) {
    py::dict d;
    for (const auto& kv : n) d[py::str(kv.first.as<std::string>())] = yaml_to_python(kv.second);
    return d;
  }
  if (n.IsSequence()) {
    py::list l;
    for (const auto& e : n) l.append(yaml_to_python(e));
    return l;
  }
  if (!n.IsScalar()) return py::none();
  const std::string s = n.Scalar();
  if (n.Tag() == "!") return py::str(s);  // quoted
  if (s == "true") return py::bool_(true);
  if (s == "false") return py::bool_(false);
  long long i = 0;
  if (whole_match_int(s, i)) return py::int_(i);
  double x = 0.0;
  if (whole_match_double(s, x)) return py::float_(x);
  return py::str(s);
}

py::object config_dict(const Config& c) { return yaml_to_python(YAML::Load(config_to_yaml(c))); }

}  // namespace

void bind_config(py::module_& m) {
  py::class_<ConfigHandle>(m, "Config", R"doc(
The run's constant configuration: every number of the paper with its default.

    c = aif.Config()                       # defaults
    c = aif.Config.load("my.yaml")         # defaults, then the file (a partial config is fine)
    c.set("voices.goal.weight", 1.5)       # one entry, checked like `aif run --set`
    c.to_dict()["voices"]["goal"]["weight"]

Unknown keys, wrong types, NaN/inf and out-of-range values raise ValueError with the CLI's
one-line message naming the key. Checks between entries run in validate() and when an Episode
is made.)doc")
      .def(py::init<>())
      .def_static(
          "load",
          [](const std::string& path) {
            ConfigHandle h;
            load_config_file(path, h.config);
            h.source = path;
            return h;
          },
          py::arg("path"), "Defaults overridden by the entries of the YAML file `path`.")
      .def(
          "set",
          [](ConfigHandle& h, const std::string& key, const py::object& value) -> ConfigHandle& {
            apply_config_override(key + "=" + yaml_text(value), h.config);
            return h;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Overrides one entry (e.g. set('primitives.forward', [0.8, 0])); returns self.")
      .def(
          "set_yaml",
          [](ConfigHandle& h, const std::string& assignment) -> ConfigHandle& {
            apply_config_override(assignment, h.config);
            return h;
          },
          py::arg("assignment"), py::return_value_policy::reference_internal,
          "Overrides one entry from 'key=value' exactly as `--set key=value` does; returns self.")
      .def(
          "get",
          [](const ConfigHandle& h, const std::string& key) {
            py::object node = config_dict(h.config);
            std::stringstream ss(key);
            std::string part;
            while (std::getline(ss, part, '.')) {
              if (!py::isinstance<py::dict>(node) || !node.contains(part))
                throw py::key_error(key);
              node = node[py::str(part)];
            }
            return node;
          },
          py::arg("key"), "One entry's value (or a group's dict) by its dotted key.")
      .def(
          "validate",
          [](const ConfigHandle& h) { validate_config(h.config, h.source); },
          "Cross-entry checks (the ones `aif run` makes after every --set); raises ValueError.")
      .def("to_dict", [](const ConfigHandle& h) { return config_dict(h.config); },
           "Every entry as nested dicts, in the order `aif config` prints them.")
      .def("to_yaml", [](const ConfigHandle& h) { return config_to_yaml(h.config); },
           "The complete effective config as commented YAML (what `aif config` prints).")
      .def("copy", [](const ConfigHandle& h) { return h; })
      .def("__copy__", [](const ConfigHandle& h) { return h; })
      .def("__deepcopy__", [](const ConfigHandle& h, py::dict) { return h; }, py::arg("memo"))
      .def_readonly("source", &ConfigHandle::source,
                    "The name errors are reported under ('config' or the loaded file).")
      .def_static("keys", &config_keys, "All keys, in print order.")
      .def("__repr__", [](const ConfigHandle& h) { return "<aif.Config from " + h.source + ">"; });
}

}  // namespace aif::py_bindings
