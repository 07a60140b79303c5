// Real floor plans as scenes (docs/scenes.md, "Importing floor plans"). A reader turns one
// plan of a published dataset into a FloorPlan: the room (the outline's bounding box) and the
// boxes inside it, in metres; floorplan_to_scene then places home and the object in it.
//   HouseExpo (read_houseexpo): JSON, the outline of the free space as one polygon "verts" in
//     metres; everything inside the bounding box but outside the polygon becomes boxes, and a
//     doorway is simply where the polygon leaves a gap between two wall parts.
//   R2V (read_r2v): the text annotations of the FloorplanTransformation repository, one element
//     a line "x1 y1 x2 y2 category dummy dummy" in pixels: walls and doors are centre lines,
//     icons rectangles. Walls become thin boxes with the doors on them cut out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

enum class FloorPlanFormat { kHouseExpo, kR2V };

// What to do with a door narrower than the robot: leave the wall whole there, or refuse the plan.
enum class NarrowDoors { kClose, kRefuse };

struct FloorPlanOptions {
  double px_per_m = 0.0;         // R2V: pixels per metre; 0: from door_width (-)
  double door_width = 0.8;       // R2V without px_per_m: the median door is this wide (m)
  double wall_thickness = 0.1;   // R2V walls, HouseExpo walls of no thickness, the room's own (m)
  double wall_height = 0.5;      // walls and the parts outside the outline (m)
  double furniture_height = 0.6; // R2V icons (m)
  double step = 0.1;             // HouseExpo: the largest step of a staircase along a slanted edge (m)
  double robot_diameter = 0.4;   // doors narrower than this are narrow (m)
  NarrowDoors narrow_doors = NarrowDoors::kClose;
};

// A plan in metres: the room [x0, x1] x [y0, y1] and the boxes in the same frame.
struct FloorPlan {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  std::vector<Obstacle> boxes;  // walls and the parts outside the outline first, then furniture
  int walls = 0;                // boxes that are walls or parts outside the outline
  int furniture = 0;            // boxes that are furniture
  int doors = 0;                // doors cut out of walls (R2V)
  int narrow_doors_closed = 0;  // doors narrower than the robot left closed (R2V)
  int slanted_edges = 0;        // edges off both axes (HouseExpo: staircases; R2V: yawed walls)
};

// The plan in `text`; `source` names it in messages. InputError "<source>: <what>" for a file
// that is not a plan of the format, or a plan the world cannot represent (exit status 2).
FloorPlan read_houseexpo(const std::string& text, const std::string& source, const FloorPlanOptions& options);
FloorPlan read_r2v(const std::string& text, const std::string& source, const FloorPlanOptions& options);
FloorPlan read_floorplan(FloorPlanFormat format, const std::string& text, const std::string& source,
                         const FloorPlanOptions& options);

// How home and the object are placed.
struct PlacementOptions {
  uint64_t seed = 0;        // the same seed and plan always give the same scene
  double min_path = 3.0;    // the oracle's path from home to the object at least this long (m)
  double clearance = 0.1;   // home and object keep robot.radius + task.jitter + this from every box (m)
};

struct ImportedScene {
  Scene scene;
  double path_length = 0.0;  // the oracle's path from home to the object (m)
  double free_area = 0.0;    // the largest connected free region, for the robot's centre (m^2)
  int walls = 0, furniture = 0;  // the plan's boxes kept in the room (the rest lie on its walls)
};

// The plan as a scene: the room moved to the origin, its walls the room's own (boxes are clipped
// to it), home and the object drawn by the seed in the largest region the robot's centre can
// reach, a path of at least min_path apart; every value rounded to the millimetre. Validated
// with validate_scene. InputError "<source>: <why>" when the plan leaves no such places.
ImportedScene floorplan_to_scene(const FloorPlan& plan, const Config& config, const FloorPlanOptions& options,
                                 const PlacementOptions& placement, const std::string& source);

}  // namespace aif
