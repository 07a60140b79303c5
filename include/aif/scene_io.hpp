// Reading, validating and printing scenes (YAML, format in README.md).
#pragma once

#include <string>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

// Parses a scene file; throws InputError naming the file and key on any problem.
Scene load_scene_file(const std::string& path);

// Parses scene YAML text; `source` names it in error messages.
Scene parse_scene_yaml(const std::string& text, const std::string& source);

// Geometry checks against the robot: home and object inside the room (by the robot radius /
// object half-size) and not inside an obstacle. Throws InputError.
void validate_scene(const Scene& scene, const Config& config, const std::string& source);

std::string scene_to_yaml(const Scene& scene);

}  // namespace aif
