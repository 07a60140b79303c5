// How good the final occupancy map is: precision and recall of "occupied" (P > 0.5) against the
// true obstacles, over the cells the robot observed (uncertainty below 1).
#pragma once

#include <cstdint>
#include <vector>

#include "aif/belief.hpp"
#include "aif/scene.hpp"

namespace aif {

// 1 for cells whose square overlaps an obstacle footprint, or that lie on the room's border
// (the walls stand just outside the grid and their hits land in the border cells).
std::vector<uint8_t> true_occupancy(const Scene& scene, const GridGeometry& grid);

struct MapScore {
  double precision = 0.0;  // TP / (TP + FP); 1 when nothing was marked occupied
  double recall = 0.0;     // TP / (TP + FN); 1 when no observed cell is truly occupied
  int observed_cells = 0;
  int true_positive = 0, false_positive = 0, false_negative = 0;
};

MapScore score_map(const Belief& belief, const std::vector<uint8_t>& truth);

// Separating-axis test: does the axis-aligned square [x0,x1]x[y0,y1] overlap the obstacle's
// yawed rectangle with positive area?
bool cell_overlaps_obstacle(const Obstacle& o, double x0, double y0, double x1, double y1);

}  // namespace aif
