// Geometry of the belief maps (sec 6): an nx x ny grid of cells over the room [0,W] x [0,H],
// row-major with cell (i, j) at column i (x) and row j (y). Includes the exact ray traversal
// (Amanatides & Woo 1987) used to update the occupancy map.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace aif {

struct GridGeometry {
  int nx = 72;
  int ny = 72;
  double width = 6.0;
  double height = 6.0;

  double cell_w() const { return width / nx; }
  double cell_h() const { return height / ny; }
  int size() const { return nx * ny; }
  int index(int i, int j) const { return j * nx + i; }
  bool inside(int i, int j) const { return i >= 0 && j >= 0 && i < nx && j < ny; }
  // Cell holding (x, y), clamped into the grid (points on or past the border map to the
  // border cells, where walls are).
  int col(double x) const { return clamp_index(floor_to_int(x / cell_w()), nx); }
  int row(double y) const { return clamp_index(floor_to_int(y / cell_h()), ny); }
  int cell_index(double x, double y) const { return index(col(x), row(y)); }
  // floor() for the grid's range of values, without the libm call baseline x86-64 makes;
  // values beyond int range saturate first, and a NaN is taken as -1e9 (outside any grid),
  // never converted.
  static int floor_to_int(double q) {
    q = q >= -1e9 ? (q <= 1e9 ? q : 1e9) : -1e9;
    const int i = static_cast<int>(q);
    return q < i ? i - 1 : i;
  }
  static int clamp_index(int i, int n) { return i < 0 ? 0 : (i >= n ? n - 1 : i); }
  double center_x(int i) const { return (i + 0.5) * cell_w(); }
  double center_y(int j) const { return (j + 0.5) * cell_h(); }

  bool operator==(const GridGeometry&) const = default;
};

// Mean of `map` over the (2w+1)^2 window around cell (i, j), counting in-grid cells only.
double window_mean(const std::vector<double>& map, const GridGeometry& g, int i, int j, int w);

}  // namespace aif

