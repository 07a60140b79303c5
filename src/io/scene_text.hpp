// The scene's words in messages, shared by its reader (scene_io.cpp) and its checks
// (scene_validation.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <string>

#include "aif/scene_io.hpp"
#include "io/yaml_read.hpp"

namespace aif {

// "(x, y)" for messages (appending, as GCC 12 warns falsely on "literal" + std::string&&).
inline std::string point_text(std::array<double, 2> p) {
  std::string out = "(";
  out += io::format_short(p[0]);
  out += ", ";
  out += io::format_short(p[1]);
  return out += ")";
}

inline std::string obstacle_count_text(std::size_t n) {
  return std::to_string(n) + " boxes; a scene holds at most " +
         std::to_string(SceneLimits::kMaxObstacles);
}

}  // namespace aif
