// The room: walls, furniture boxes, home and object. Immutable once loaded and validated.
// Coordinates are metres in the room frame: x, y in [0, width] x [0, height], z up.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace aif {

struct Obstacle {
  std::array<double, 2> center{0.0, 0.0};  // footprint centre (m)
  std::array<double, 2> size{0.5, 0.5};    // full footprint lengths along its own x, y (m)
  double height = 0.6;                     // (m)
  double yaw_deg = 0.0;                    // rotation about z (deg)
};

// The object search's prior over the object's place (task.object_known: false,
// docs/object-search.md), when the scene gives one: each cell of the belief's grid weighs
// `background` plus the weight of every region that holds its centre, and the prior is the
// weights normalised. Without it the prior is uniform.
struct PriorRegion {
  std::array<double, 2> center{0.0, 0.0};  // (m)
  std::array<double, 2> size{1.0, 1.0};    // full lengths along its own x, y (m)
  double yaw_deg = 0.0;                    // rotation about z (deg)
  double weight = 1.0;                     // added to the cells it holds (-)
};

struct ObjectPrior {
  double background = 1.0;  // the weight of a cell in no region (-)
  std::vector<PriorRegion> regions;
};

struct Scene {
  double width = 6.0;    // room extent along x (m), sec 2
  double height = 6.0;   // room extent along y (m), sec 2
  double wall_thickness = 0.1;  // enclosing walls, outside [0,width]x[0,height] (m)
  double wall_height = 0.5;     // (m)
  std::array<double, 2> home{0.8, 0.8};    // nominal home (m), sec 2
  std::array<double, 2> object{4.8, 4.8};  // nominal object position (m), sec 2
  std::vector<Obstacle> obstacles;
  std::optional<ObjectPrior> object_prior;  // the object search's prior; none: uniform
};

// The default furnished room: 6 m x 6 m, five boxes; the straight line home -> object crosses
// at least one of them.
Scene default_scene();

// True when point p lies inside the rectangle (centre, full lengths, yaw about z) grown by
// `margin` (m).
bool rectangle_contains(std::array<double, 2> center, std::array<double, 2> size, double yaw_deg,
                        std::array<double, 2> p, double margin = 0.0);

// True when point p lies inside the obstacle's footprint grown by `margin` (m).
bool obstacle_contains(const Obstacle& o, std::array<double, 2> p, double margin = 0.0);

// True when point p keeps `clearance` (m) from the walls and from every box.
bool position_clear(const Scene& scene, std::array<double, 2> p, double clearance);

}  // namespace aif
