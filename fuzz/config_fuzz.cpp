// libFuzzer target: any byte string as a config file. Bad input must end as an InputError
// (the CLI's one-line message); anything else (a crash, another exception, a sanitizer report)
// is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aif/config_io.hpp"
#include "aif/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  aif::Config config;
  try {
    aif::parse_config_yaml(text, "fuzz.yaml", config);
    aif::validate_config(config, "fuzz.yaml");
    // A valid config prints and reads back to itself.
    aif::Config again;
    aif::parse_config_yaml(aif::config_to_yaml(config), "printed", again);
    if (aif::config_to_yaml(again) != aif::config_to_yaml(config)) __builtin_trap();
  } catch (const aif::InputError&) {
  }
  return 0;
}
