// The small room several tests share: 4 m x 4 m, home at (0.5, 0.5), one 1 m x 1 m box 0.6 m
// tall in the middle, covering [1.5, 2.5] x [1.5, 2.5].
#pragma once

#include "aif/math.hpp"
#include "aif/scene.hpp"

namespace aif::testing_rooms {

inline Scene box_room(Vec2 object) {
  Scene s;
  s.width = 4.0;
  s.height = 4.0;
  s.home = {0.5, 0.5};
  s.object = {object.x, object.y};
  Obstacle box;
  box.center = {2.0, 2.0};
  box.size = {1.0, 1.0};
  box.height = 0.6;
  box.yaw_deg = 0.0;
  s.obstacles.push_back(box);
  return s;
}

}  // namespace aif::testing_rooms
