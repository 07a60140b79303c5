// Checks every generated room must pass, shared by the random-room and room-family tests.
#pragma once

#include <gtest/gtest.h>

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/oracle.hpp"
#include "aif/scene.hpp"
#include "aif/scene_io.hpp"

namespace aif::testing_checks {

// Home and the object reachable for the robot grown by `margin`, from every corner of the
// squares they may jitter to (task.jitter), the object's square turned as the task turns it.
inline void expect_reachable_from_jitter_corners(const Config& c, const Scene& s, double margin) {
  const Vec2 home{s.home[0], s.home[1]}, object{s.object[0], s.object[1]};
  const Oracle oracle(s, c.robot.radius + margin);
  const double j = c.task.jitter;
  for (double dx : {-j, j})
    for (double dy : {-j, j}) {
      const Vec2 h{home.x + dx, home.y + dy}, o{object.x - dy, object.y + dx};
      EXPECT_TRUE(oracle.free(h));
      EXPECT_TRUE(oracle.free(o));
      EXPECT_TRUE(oracle.shortest_path(h, o).reachable);
    }
}

// The scene's YAML reads back to the same scene, bit for bit.
inline void expect_exact_yaml_round_trip(const Scene& s) {
  const std::string yaml = scene_to_yaml(s);
  const Scene back = parse_scene_yaml(yaml, "yaml");
  EXPECT_EQ(scene_to_yaml(back), yaml);
  ASSERT_EQ(back.obstacles.size(), s.obstacles.size());
  for (size_t k = 0; k < s.obstacles.size(); ++k) {
    EXPECT_EQ(back.obstacles[k].center, s.obstacles[k].center);
    EXPECT_EQ(back.obstacles[k].size, s.obstacles[k].size);
    EXPECT_EQ(back.obstacles[k].yaw_deg, s.obstacles[k].yaw_deg);
  }
}

}  // namespace aif::testing_checks
