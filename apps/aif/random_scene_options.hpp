// The room generator's knobs on the command line, shared by `aif scene random` and `aif eval`.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "aif/random_scene.hpp"

namespace aif::cli {

struct RandomSceneOptions {
  RandomSceneParams params;
  std::string clutter;  // "X" or "LO:HI"
};

// --obstacles, --clutter, --min-gap, --narrow-gaps, --narrow-gap, --dead-ends, --room-width,
// --room-height, --min-separation, --flush (in option group "random scenes").
void add_random_scene_options(CLI::App& cmd, RandomSceneOptions& o);

// The parameters with --clutter parsed. Throws InputError.
RandomSceneParams resolve_random_scene(const RandomSceneOptions& o);

// The first of those options given on `cmd`'s command line ("" if none).
std::string given_random_scene_option(const CLI::App& cmd);

}  // namespace aif::cli
