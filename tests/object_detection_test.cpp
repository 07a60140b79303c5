// The object detector: range, field of view, line of sight through the Bullet world (a box in
// the way), the miss probability and the position noise, determinism of its stream.
#include "aif/object_detection.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "box_room.hpp"

namespace aif {
namespace {

// The shared 4 m room, its box covering [1.5, 2.5] x [1.5, 2.5], 0.6 m tall.
Scene detection_box_room() { return testing_rooms::box_room({3.2, 2.0}); }

ObjectPose on_floor(double x, double y) { return {x, y, 0.04, 0.0}; }

TEST(ObjectDetection, RangeAndFieldOfView) {
  DetectionConfig cfg;  // 2.5 m, 90 deg
  const Pose2 p{1.0, 1.0, 0.0};
  EXPECT_TRUE(in_detection_view(cfg, p, {3.4, 1.0}));    // 2.4 m ahead
  EXPECT_FALSE(in_detection_view(cfg, p, {3.6, 1.0}));   // 2.6 m: beyond range
  EXPECT_TRUE(in_detection_view(cfg, p, {2.0, 1.9}));    // 42 deg to the left
  EXPECT_FALSE(in_detection_view(cfg, p, {2.0, 2.1}));   // 48 deg: outside the view
  EXPECT_FALSE(in_detection_view(cfg, p, {0.0, 1.0}));   // behind
  cfg.fov_deg = 360.0;
  EXPECT_TRUE(in_detection_view(cfg, p, {0.0, 1.0}));
}

TEST(ObjectDetection, NeedsAClearLineOfSight) {
  const Config c;
  const World w(detection_box_room(), c, {3.2, 2.0});
  DetectionConfig cfg;
  cfg.range = 3.0;
  // In range and view, but behind the box.
  EXPECT_TRUE(in_detection_view(cfg, {0.5, 2.0, 0.0}, {3.2, 2.0}));
  EXPECT_FALSE(object_detectable(cfg, {0.5, 2.0, 0.0}, on_floor(3.2, 2.0), w));
  // The same distance past the box's side: seen.
  EXPECT_TRUE(object_detectable(cfg, {0.5, 0.8, 0.0}, on_floor(3.2, 0.8), w));
  // Beyond range, outside the view: not.
  cfg.range = 2.5;
  EXPECT_FALSE(object_detectable(cfg, {0.5, 0.8, 0.0}, on_floor(3.2, 0.8), w));
  cfg.range = 3.0;
  EXPECT_FALSE(object_detectable(cfg, {0.5, 0.8, kPi}, on_floor(3.2, 0.8), w));
}

TEST(ObjectDetection, MissesAtItsRateAndReportsWithNoise) {
  const Config c;
  const World w(detection_box_room(), c, {3.2, 0.8});
  DetectionConfig cfg;
  cfg.range = 3.0;
  cfg.miss_probability = 0.25;
  cfg.position_sigma = 0.05;
  const Pose2 p{0.5, 0.8, 0.0};
  const ObjectPose o = on_floor(3.2, 0.8);
  Rng rng(7);
  const int n = 4000;
  int hits = 0;
  double sx = 0.0, sxx = 0.0;
  for (int k = 0; k < n; ++k) {
    const ObjectDetection d = detect_object(cfg, p, o, false, w, rng);
    EXPECT_EQ(d.detected, d.of_object);  // no false detections by default
    if (!d.detected) continue;
    ++hits;
    sx += d.position.x - o.x;
    sxx += (d.position.x - o.x) * (d.position.x - o.x);
  }
  // 3000 expected; the binomial sd is sqrt(4000 x 0.75 x 0.25) = 27.
  EXPECT_NEAR(hits, 3000, 120);
  EXPECT_NEAR(sx / hits, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sxx / hits), 0.05, 0.005);
  // Held, or behind the box: nothing, and no draw is taken.
  Rng a(3), b(3);
  EXPECT_FALSE(detect_object(cfg, p, o, true, w, a).detected);
  EXPECT_FALSE(detect_object(cfg, {0.5, 2.0, 0.0}, on_floor(3.2, 2.0), false, w, a).detected);
  EXPECT_EQ(a.next_u64(), b.next_u64());
}

TEST(ObjectDetection, FalseDetectionsLieInTheView) {
  const Config c;
  const World w(detection_box_room(), c, {3.2, 0.8});
  DetectionConfig cfg;
  cfg.false_probability = 0.5;
  const Pose2 p{0.5, 0.5, 0.5};
  const ObjectPose far_away = on_floor(3.5, 3.5);  // 4.2 m: never truly seen
  Rng rng(11);
  int reports = 0;
  for (int k = 0; k < 2000; ++k) {
    const ObjectDetection d = detect_object(cfg, p, far_away, false, w, rng);
    EXPECT_FALSE(d.of_object);
    if (!d.detected) continue;
    ++reports;
    EXPECT_TRUE(in_detection_view(cfg, p, d.position));
  }
  EXPECT_NEAR(reports, 1000, 100);
}

TEST(ObjectDetection, OneSeedOneSequence) {
  const Config c;
  const World w(detection_box_room(), c, {3.2, 0.8});
  DetectionConfig cfg;
  cfg.range = 3.0;
  Rng a(42), b(42);
  for (int k = 0; k < 100; ++k) {
    const ObjectDetection x = detect_object(cfg, {0.5, 0.8, 0.0}, on_floor(3.2, 0.8), false, w, a);
    const ObjectDetection y = detect_object(cfg, {0.5, 0.8, 0.0}, on_floor(3.2, 0.8), false, w, b);
    EXPECT_EQ(x.detected, y.detected);
    EXPECT_EQ(x.position.x, y.position.x);
    EXPECT_EQ(x.position.y, y.position.y);
  }
}

}  // namespace
}  // namespace aif
