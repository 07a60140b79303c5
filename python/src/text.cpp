// Text typed in Python and echoed in messages (bindings.hpp: quoted, plain_text). The messages
// reach Python through std::exception::what(), a C string: a NUL in a key would cut them, and
// a newline or an ESC sequence would break the one-line promise or reach the terminal.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {
constexpr size_t kEchoLimit = 80;  // characters of a user's text shown in a message
bool is_control(unsigned char c) { return c < 0x20 || c == 0x7f; }
}  // namespace

std::string quoted(const std::string& text) {
  std::string out = "\"";
  size_t shown = 0;
  for (const char ch : text) {
    if (shown == kEchoLimit) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(ch);
    if (is_control(c)) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else {
      out += ch;
    }
    ++shown;
  }
  return out + "\"";
}

const std::string& plain_text(const std::string& text, const char* what) {
  for (const char ch : text) {
    if (is_control(static_cast<unsigned char>(ch)))
      throw InputError(std::string(what) + " " + quoted(text) +
                       ": expected text without control characters (a NUL, a newline, ESC)");
  }
  return text;
}

uint64_t seed_value(const py::handle& seed, const std::string& what) {
  // Python's own integers and anything with __index__ (NumPy's), never a bool or a float.
  if (PyBool_Check(seed.ptr()) || !PyIndex_Check(seed.ptr()))
    throw py::type_error(what + ": expected an integer seed, got " +
                         py::str(py::type::handle_of(seed).attr("__name__")).cast<std::string>());
  const py::int_ value = py::reinterpret_steal<py::int_>(PyNumber_Index(seed.ptr()));
  if (!value) throw py::error_already_set();
  int overflow = 0;
  const long long small = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
  if (overflow == 0 && small >= 0) return static_cast<uint64_t>(small);
  if (overflow > 0) {
    const unsigned long long big = PyLong_AsUnsignedLongLong(value.ptr());
    if (!PyErr_Occurred()) return big;
    PyErr_Clear();
  }
  std::string text = py::repr(value).cast<std::string>();
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  throw InputError(what + ": expected an integer in [0, 2**64 - 1], got " + text);
}

std::vector<uint64_t> seed_values(const py::handle& seeds, const std::string& what) {
  if (py::isinstance<py::str>(seeds) || !py::hasattr(seeds, "__iter__"))
    throw py::type_error(what + ": expected a sequence of integer seeds");
  std::vector<uint64_t> out;
  if (py::hasattr(seeds, "__len__")) out.reserve(py::len(seeds));
  size_t i = 0;
  for (const py::handle s : seeds) out.push_back(seed_value(s, what + "[" + std::to_string(i++) + "]"));
  return out;
}

}  // namespace aif::py_bindings
