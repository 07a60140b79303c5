// Keeps the free object in the room's free space. The base never enters a wall or a box (the
// motion check sweeps its footprint), but the arm and fingers reach past it, and a kinematic
// finger pressing the object into a wall or a box can push it in, or through a thin wall, where
// the task could never be finished. After each physics substep the world moves an object whose
// centre came closer than its half size to a wall, or inside a box grown by its half size, back
// to the nearest point outside (the walls count as infinitely strong).
#pragma once

#include <vector>

#include "aif/math.hpp"
#include "aif/scene.hpp"

namespace aif::world_detail {

// The nearest point to `p` that is at least `margin` inside the room and outside every obstacle
// grown by `margin` (each pushed out through its nearest face, in the scene's order); `p`
// itself when it already is.
Vec2 contain_point(Vec2 p, double margin, double room_width, double room_height,
                   const std::vector<Obstacle>& obstacles);

}  // namespace aif::world_detail
