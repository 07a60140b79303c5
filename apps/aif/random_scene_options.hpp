// The room generator's knobs on the command line, shared by `aif scene random` and `aif eval`:
// shortcuts for the config keys random_scene.* (include/aif/config.def), applied after --config
// and before --set, so `--obstacles 8` and `--set random_scene.obstacles=8` do the same.
#pragma once

#include <CLI/CLI.hpp>
#include <array>
#include <string>

#include "aif/config.hpp"

namespace aif::cli {

// One shortcut: the option and the key it sets (--clutter X|LO:HI sets random_scene.clutter
// and random_scene.clutter_max).
struct RandomSceneShortcut {
  const char* option;
  const char* key;
  const char* help;
};
inline constexpr std::array<RandomSceneShortcut, 11> kRandomSceneShortcuts = {{
    {"--family", "random_scene.family",
     "room family: furnished, divider, zigzag, utrap, corridor, narrow-door, house"},
    {"--obstacles", "random_scene.obstacles", "furniture boxes per room"},
    {"--clutter", "random_scene.clutter", "floor fraction covered by furniture, X or a range LO:HI"},
    {"--min-gap", "random_scene.min_gap",
     "narrowest opening between boxes or a box and a wall, unless flush (m)"},
    {"--narrow-gaps", "random_scene.narrow_gaps", "boxes placed with a narrow opening to a neighbour"},
    {"--narrow-gap", "random_scene.narrow_gap", "width of those narrow openings (m)"},
    {"--dead-ends", "random_scene.dead_ends", "U-shaped traps across the way home -> object (0-4)"},
    {"--room-width", "random_scene.width", "room extent along x (m)"},
    {"--room-height", "random_scene.height", "room extent along y (m)"},
    {"--min-separation", "random_scene.min_separation", "home-object distance at least (m)"},
    {"--flush", "random_scene.flush_fraction", "share of boxes pushed flush against a wall"},
}};

struct RandomSceneOptions {
  std::array<std::string, kRandomSceneShortcuts.size()> values;  // as typed, per shortcut
};

// The shortcuts above, in option group "random scenes".
void add_random_scene_options(CLI::App& cmd, RandomSceneOptions& o);

// Sets the keys of the shortcuts given on `cmd`'s command line. Throws InputError
// "--obstacles: random_scene.obstacles: expected ...".
void apply_random_scene_options(const CLI::App& cmd, const RandomSceneOptions& o, Config& config);

// The first of those options given on `cmd`'s command line ("" if none).
std::string given_random_scene_option(const CLI::App& cmd);

}  // namespace aif::cli
