// The stepping guard of bindings.hpp: which planners are inside a step right now, on which
// thread, and the aif.Episode each belongs to.
#include <stdexcept>
#include <string>
#include <thread>
#include <unordered_map>

#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

struct Entry {
  PyObject* owner;  // borrowed: the call that steps holds a reference for the whole step
  std::thread::id thread;
};

// Guarded by the GIL (see bindings.hpp), so no lock of its own.
std::unordered_map<const Planner*, Entry>& stepping_now() {
  static std::unordered_map<const Planner*, Entry> m;
  return m;
}

[[noreturn]] void refuse(const char* what) {
  throw std::runtime_error(std::string("aif.") + what +
                           ": the episode is stepping (run() or step() on another thread, or "
                           "this call comes from one of its voices); call it between steps");
}

}  // namespace

Stepping::Stepping(const Planner& planner, py::handle owner, const char* what)
    : planner_(&planner) {
  if (!stepping_now().emplace(&planner, Entry{owner.ptr(), std::this_thread::get_id()}).second)
    refuse(what);
}

Stepping::~Stepping() { stepping_now().erase(planner_); }

void Stepping::check(const Planner& planner, Access access, const char* what) {
  const auto it = stepping_now().find(&planner);
  if (it == stepping_now().end()) return;
  if (access == Access::kRead && it->second.thread == std::this_thread::get_id()) return;
  refuse(what);
}

void Stepping::check_voice(const Voice& voice, const char* what) {
  for (const auto& [planner, entry] : stepping_now()) {
    for (const auto& v : planner->voices())
      if (v.get() == &voice) refuse(what);
  }
}

py::handle Stepping::owner(const Planner& planner) {
  const auto it = stepping_now().find(&planner);
  return it == stepping_now().end() ? py::handle() : py::handle(it->second.owner);
}

}  // namespace aif::py_bindings
