#include <algorithm>
#include <stdexcept>

#include "aif/error.hpp"
#include "aif/voice_registry.hpp"

namespace aif {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) (out += out.empty() ? "" : ", ") += n;
  return out;
}

}  // namespace

void VoiceRegistry::add(std::string name, VoiceFactory make) {
  if (contains(name)) throw std::logic_error("voice \"" + name + "\" registered twice");
  names_.push_back(std::move(name));
  factories_.push_back(std::move(make));
}

bool VoiceRegistry::contains(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

std::string VoiceRegistry::problem(const std::vector<std::string>& names) const {
  if (names.empty()) return "expected at least one voice";
  for (size_t i = 0; i < names.size(); ++i) {
    if (!contains(names[i]))
      return "unknown voice \"" + names[i] + "\" (known: " + joined(names_) + ")";
    if (std::find(names.begin(), names.begin() + static_cast<long>(i), names[i]) !=
        names.begin() + static_cast<long>(i))
      return "voice \"" + names[i] + "\" listed twice";
  }
  return {};
}

std::unique_ptr<Voice> VoiceRegistry::make(std::string_view name, const Config& config) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end())
    throw InputError("unknown voice \"" + std::string(name) + "\" (known: " + joined(names_) + ")");
  std::unique_ptr<Voice> voice = factories_[static_cast<size_t>(it - names_.begin())](config);
  if (!voice || voice->name() != name)
    throw std::logic_error("the factory of voice \"" + std::string(name) + "\" made " +
                           (voice ? "\"" + voice->name() + "\"" : std::string("nothing")));
  return voice;
}

std::vector<std::unique_ptr<Voice>> VoiceRegistry::make_listed(const Config& config) const {
  const std::vector<std::string>& listed = config.planner.voices;
  if (const std::string why = problem(listed); !why.empty())
    throw InputError("config: planner.voices: " + why);
  std::vector<std::unique_ptr<Voice>> voices;
  for (const std::string& name : listed) voices.push_back(make(name, config));
  return voices;
}

}  // namespace aif
