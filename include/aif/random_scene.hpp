// Procedural rooms: walls, furniture boxes of random size, position and yaw, and home and object
// placed apart, with a collision-free path between them guaranteed by the oracle (a draw that
// fails any check is rejected and redrawn from the same stream, so a seed always gives the same
// room). The room family (random_scene.family) says what is drawn: `furnished` is one room of
// furniture with the difficulty knobs clutter (floor fraction covered), the narrowest opening
// allowed between boxes (and boxes and walls), a number of deliberately narrow gaps, and U-shaped
// dead ends across the way from home to the object, opening toward home; the other families
// (divider, zigzag, utrap, corridor, narrow-door, house) build walls with doors and draw their
// own furniture (src/world/families/, docs/scenes.md).
#pragma once

#include <cstdint>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

// The knobs are the config keys random_scene.* (include/aif/config.def: RandomSceneConfig).
// Throws InputError "random scene: random_scene.<key>: ..." for a knob outside its range, one
// that does not fit the robot (narrow_gap, room for home and object, min_separation), one the
// family does not read set away from its default, or a room too small for the family.
void validate_random_scene_params(const Config& config);

// Does `family` draw its own room size (corridor, house), leaving random_scene.width and height
// unread?
bool family_draws_own_size(RoomFamily family);

struct RandomSceneResult {
  Scene scene;
  double clutter = 0.0;    // the target clutter drawn for this room (-); furnished only, else 0
  int attempts = 0;        // draws until one passed every check (-)
};

// A valid, reachable room for `seed` with the knobs config.random_scene, deterministic across
// platforms (aif::Rng). Reachability is checked for the robot grown by random_scene.clearance,
// from every point home may jitter to (task.jitter) to every point the object may jitter to.
// Throws InputError if 2000 draws fail (the knobs ask for an impossible room).
RandomSceneResult random_scene(const Config& config, uint64_t seed);

}  // namespace aif
