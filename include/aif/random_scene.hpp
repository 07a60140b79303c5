// Procedural rooms: walls, furniture boxes of random size, position and yaw, and home and object
// placed apart, with a collision-free path between them guaranteed by the oracle (a draw that
// fails any check is rejected and redrawn from the same stream, so a seed always gives the same
// room). Difficulty knobs: clutter (floor fraction covered), the narrowest opening allowed
// between boxes (and boxes and walls), a number of deliberately narrow gaps, and U-shaped dead
// ends across the way from home to the object, opening toward home.
#pragma once

#include <cstdint>
#include <string>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

struct RandomSceneParams {
  double width = 6.0;            // room extent along x (m)
  double height = 6.0;           // room extent along y (m)
  int obstacles = 6;             // furniture boxes (-)
  double clutter = 0.12;         // floor fraction the furniture covers (-); the default room: 0.10
  double clutter_max = -1.0;     // > clutter: draw the clutter uniformly in [clutter, clutter_max]
  double min_gap = 0.8;          // narrowest opening between two boxes, or a box and a wall,
                                 // unless flush against the wall (m); 2 x robot.radius + 0.4
  int narrow_gaps = 0;           // boxes placed on purpose with a narrow opening to a neighbour (-)
  double narrow_gap = 0.55;      // width of those openings (m); must exceed 2 x robot.radius
  int dead_ends = 0;             // U-shaped traps across the way home -> object (-)
  double flush_fraction = 0.35;  // share of boxes pushed flush against a wall (-)
  double min_separation = 3.0;   // home-object distance at least (m)
  double clearance = 0.1;        // extra free margin around home and object beyond the robot
                                 // radius and the per-seed jitter, and for the oracle check (m)
};

// Throws InputError naming the bad field ("--clutter: expected ...").
void validate_random_scene_params(const RandomSceneParams& p, const Config& config);

struct RandomSceneResult {
  Scene scene;
  double clutter = 0.0;    // the target clutter drawn for this room (-)
  int attempts = 0;        // draws until one passed every check (-)
};

// A valid, reachable room for `seed`, deterministic across platforms (aif::Rng). Reachability is
// checked for the robot grown by `clearance`, from every point home may jitter to
// (task.jitter) to every point the object may jitter to. Throws InputError if 2000 draws fail
// (the knobs ask for an impossible room).
RandomSceneResult random_scene(const RandomSceneParams& p, const Config& config, uint64_t seed);

}  // namespace aif
