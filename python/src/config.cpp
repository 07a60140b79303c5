// aif.Config: the library's Config with its own reading and checking (config_io.hpp). A value
// set from Python is printed as the YAML text `--set key=value` would carry and goes through
// apply_config_override, so the checks and the messages are the CLI's; values are read back
// typed (config_value), so this layer parses no YAML of its own.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "aif/config_io.hpp"
#include "aif/presets.hpp"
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

// One entry's value as a Python object: bool, int, float, str, or a list of floats or strings.
py::object to_python(const ConfigValue& value) {
  return std::visit([](const auto& v) -> py::object { return py::cast(v); }, value);
}

// The entries under `prefix` ("" for all, "voices" for a section) as nested dicts, in the order
// `aif config` prints them; None when no key is under it.
py::object config_dict(const Config& c, const std::string& prefix = "") {
  py::dict root;
  bool any = false;
  for (const std::string& key : config_keys()) {
    if (!prefix.empty() && key.compare(0, prefix.size() + 1, prefix + ".") != 0) continue;
    any = true;
    py::dict node = root;
    std::size_t start = prefix.empty() ? 0 : prefix.size() + 1;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1) {
      const py::str part(key.substr(start, dot - start));
      if (!node.contains(part)) node[part] = py::dict();
      node = node[part].cast<py::dict>();
    }
    node[py::str(key.substr(start))] = to_python(config_value(c, key));
  }
  return any ? py::object(root) : py::object(py::none());
}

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
            load_config_file(plain_text(path, "Config.load: path"), h.config);
            h.source = path;
            return h;
          },
          py::arg("path"), "Defaults overridden by the entries of the YAML file `path`.")
      .def_static(
          "preset",
          [](const std::string& name) {
            ConfigHandle h;
            apply_preset(plain_text(name, "Config.preset: name"), h.config);
            h.source = "preset " + name;
            return h;
          },
          py::arg("name"),
          "A shipped preset (like --preset): 'paper' (the paper as written), 'default', "
          "'navigator'; set() applies on top. ValueError for an unknown name.")
      .def_static("presets", &preset_names, "The preset names.")
      .def(
          "set",
          [](ConfigHandle& h, const std::string& key, const py::object& value) -> ConfigHandle& {
            apply_config_override(plain_text(key, "Config.set: key") + "=" + yaml_text(value), h.config);
            return h;
          },
          py::arg("key"), py::arg("value"), py::return_value_policy::reference_internal,
          "Overrides one entry (e.g. set('primitives.forward', [0.8, 0])); returns self.")
      .def(
          "set_yaml",
          [](ConfigHandle& h, const std::string& assignment) -> ConfigHandle& {
            apply_config_override(plain_text(assignment, "Config.set_yaml: assignment"), h.config);
            return h;
          },
          py::arg("assignment"), py::return_value_policy::reference_internal,
          "Overrides one entry from 'key=value' exactly as `--set key=value` does; returns self.")
      .def(
          "get",
          [](const ConfigHandle& h, const std::string& key) -> py::object {
            plain_text(key, "Config.get: key");
            const std::vector<std::string> keys = config_keys();
            if (std::find(keys.begin(), keys.end(), key) != keys.end())
              return to_python(config_value(h.config, key));
            py::object section = config_dict(h.config, key);
            if (section.is_none()) throw py::key_error(key);
            return section;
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
