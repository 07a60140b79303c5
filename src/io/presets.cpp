#include "aif/presets.hpp"

#include <utility>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/nearest_name.hpp"
#include "presets_data.hpp"

namespace aif {

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, text] : generated::kPresets) out.emplace_back(name);
    return out;
  }();
  return names;
}

const std::string& preset_text(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> texts = [] {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& [n, t] : generated::kPresets) out.emplace_back(n, t);
    return out;
  }();
  for (const auto& [n, t] : texts)
    if (n == name) return t;
  std::string known;
  for (const std::string& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("--preset " + name + ": unknown preset" + did_you_mean(name, preset_names()) + " (expected one of " +
                   known + ")");
}

void apply_preset(const std::string& name, Config& config) {
  parse_config_yaml(preset_text(name), "preset " + name, config);
}

}  // namespace aif
