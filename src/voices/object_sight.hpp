// What a rollout would see of the object's place (the object search's information-gain term of
// the epistemic voice, docs/object-search.md; ours). A cheap stand-in for the detector's
// geometry evaluated on the belief map rather than the world: from each predicted pose, a fan
// of rays across task.detection.fov_deg about the heading, spaced so that neighbouring rays are
// at most one cell apart at task.detection.range, each marched in half-cell steps out to the
// range and stopped by the first cell the map believes occupied (that cell is seen: an object
// against a wall, or the object itself mapped as an obstacle, is visible). Cells the map has
// never observed do not block the view (the unknown is mostly free space). The cells marked over
// all of a rollout's poses are its visible region V, each counted once.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aif/belief.hpp"
#include "aif/config.hpp"
#include "aif/math.hpp"

namespace aif {

class ObjectSight {
 public:
  // Starts a new visible region (a new rollout) over a grid of `cells` cells.
  void begin(size_t cells);
  // Marks the cells visible from `pose` per `map`; returns the sum of `probability` over the
  // cells not marked before in this region.
  double look(const Belief& map, const DetectionConfig& cfg, const Pose2& pose,
              std::span<const double> probability);
  // True when `cell` is in the current region.
  bool marked(int cell) const {
    return static_cast<size_t>(cell) < stamp_.size() && stamp_[static_cast<size_t>(cell)] == now_;
  }

 private:
  // The smallest x with floor_to_int(x / cell) >= i, for i = 0 .. n: floor(x / cell) is i exactly
  // when edges[i] <= x < edges[i + 1] (x / cell, rounded, does not fall as x grows), so a march
  // finds its cells by comparisons instead of a division per sample.
  static std::vector<double> cell_edges(int n, double cell);
  void take_grid(const GridGeometry& g);

  // The rays' directions (cos and sin of each ray's angle) for a heading: rollouts that share
  // their turn share their headings step by step, so most looks find theirs here.
  const std::vector<Vec2>& directions(double theta, double fov, int rays);

  std::vector<uint32_t> stamp_;
  uint32_t now_ = 0;
  GridGeometry grid_{0, 0, 0.0, 0.0};  // whose edges these are
  std::vector<double> edges_x_, edges_y_;
  struct Fan {
    double theta = 0.0, fov = 0.0;
    int rays = -1;  // -1: empty
    std::vector<Vec2> dirs;
  };
  static constexpr size_t kFans = 32;
  Fan fans_[kFans];
  size_t next_fan_ = 0;  // the one replaced next
};

}  // namespace aif
