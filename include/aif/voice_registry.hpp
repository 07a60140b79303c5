// Voices by name, as Nav2's plugin loader finds DWB critics: every built-in voice registers a
// factory that makes it from the Config, and the planner is built from the names the config
// lists (planner.voices, default the paper's five). The planner knows this interface and
// voice.hpp only; the built-in voices are registered in one explicit list,
// src/voices/builtin_voices.cpp (a static self-registration in a static library would be
// dropped by the linker). docs/voices.md shows how to add one.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aif/config.hpp"
#include "aif/voice.hpp"

namespace aif {

// Makes one voice from the run's Config (its voices.<name> block, and whatever else it reads).
using VoiceFactory = std::function<std::unique_ptr<Voice>(const Config&)>;

class VoiceRegistry {
 public:
  // Registers `make` under `name`; a name registered twice is a programming error
  // (std::logic_error).
  void add(std::string name, VoiceFactory make);

  bool contains(std::string_view name) const;
  // The registered names, in registration order.
  const std::vector<std::string>& names() const { return names_; }

  // Why `names` cannot be a planner's list of voices, in one line, or "" when it can:
  // `unknown voice "foo" (known: goal, safety, ...)`, `voice "goal" listed twice`, or
  // `expected at least one voice`.
  std::string problem(const std::vector<std::string>& names) const;

  // One voice, made from `config`; an unknown name throws InputError.
  std::unique_ptr<Voice> make(std::string_view name, const Config& config) const;
  // The voices config.planner.voices lists, in that order (the order of the sum J). A list with
  // a problem throws InputError "config: planner.voices: <problem>".
  std::vector<std::unique_ptr<Voice>> make_listed(const Config& config) const;

 private:
  std::vector<std::string> names_;
  std::vector<VoiceFactory> factories_;  // factories_[i] makes names_[i]
};

// The built-in voices: the paper's five (sec 9.1-9.5), then the examples that are off by
// default (not in planner.voices' default). Built once, never changed.
const VoiceRegistry& builtin_voices();

}  // namespace aif
