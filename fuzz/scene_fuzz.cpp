// libFuzzer target: any byte string as a scene file; only InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string>

#include "aif/config.hpp"
#include "aif/error.hpp"
#include "aif/scene_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const aif::Scene scene = aif::parse_scene_yaml(text, "fuzz.yaml");
    aif::validate_scene(scene, aif::Config{}, "fuzz.yaml");
    const aif::Scene again = aif::parse_scene_yaml(aif::scene_to_yaml(scene), "printed");
    if (aif::scene_to_yaml(again) != aif::scene_to_yaml(scene)) __builtin_trap();
  } catch (const aif::InputError&) {
  }
  return 0;
}
