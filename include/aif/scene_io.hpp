// Reading, validating and printing scenes (YAML, format in README.md).
#pragma once

#include <string>

#include "aif/config.hpp"
#include "aif/scene.hpp"

namespace aif {

// What a scene may hold (docs/scenes.md, "Limits"): beyond these the Bullet world (single
// precision), the maps and the top-down figure (at most 2000 px across the room) no longer
// work as they should, so validate_scene refuses them. Lengths in metres.
struct SceneLimits {
  static constexpr double kMinLength = 0.001;    // every size: room sides, walls, boxes
  static constexpr double kMaxRoomSide = 100.0;  // room.width, room.height
  static constexpr double kMaxWall = 10.0;       // room.wall_thickness, room.wall_height
  static constexpr double kMaxBoxSide = 200.0;   // obstacles[i].size (each side)
  static constexpr double kMaxHeight = 10.0;     // obstacles[i].height
  static constexpr double kMaxYawDeg = 360.0;    // |obstacles[i].yaw_deg|
  static constexpr int kMaxObstacles = 1000;     // boxes in a file (random rooms draw <= 200)
  static constexpr int kMaxPriorRegions = 1000;  // object_prior.regions
  static constexpr double kMaxPriorWeight = 1e12;  // object_prior background and weights
};

// What the belief grid of one episode may take (docs/config.md, "Grid sizes and memory"): at
// most kMaxCellsPerSide cells a side (map.cells, or the room's sides over map.cell_size), and at
// most kGridMemoryBudget bytes at kGridBytesPerCell a cell: the grids of the map, the distance
// field and the object belief together took 140 to 230 bytes a cell in the heaviest preset
// (navigator, with the object search), measured as peak resident memory. 1 GiB is 4,194,304
// cells, 2048 x 2048.
struct GridLimits {
  static constexpr int kMaxCellsPerSide = 4096;
  static constexpr double kGridBytesPerCell = 256.0;
  static constexpr double kGridMemoryBudget = 1024.0 * 1024.0 * 1024.0;  // bytes, one episode
};

// Refuses a map the agent cannot honour: more cells a side than GridLimits allows (a tiny
// map.cell_size would otherwise be clamped), or a grid needing more than the memory budget.
// InputError "<source>: map.cell_size: ..." (or map.cells). validate_scene calls it.
void check_map_grid(const MapConfig& map, double width, double height, const std::string& source);

// Parses a scene file; throws InputError naming the file and key on any problem.
Scene load_scene_file(const std::string& path);

// Parses scene YAML text; `source` names it in error messages.
Scene parse_scene_yaml(const std::string& text, const std::string& source);

// Value checks (every size and coordinate within SceneLimits, box centres within the room's
// larger side of it) and geometry checks against the robot: home and object inside the room
// (by the robot radius / object half-size) and not inside an obstacle, the object reachable;
// an object_prior's weights finite and not negative, and some cell of the belief's grid
// weighing more than 0. Throws InputError.
void validate_scene(const Scene& scene, const Config& config, const std::string& source);

std::string scene_to_yaml(const Scene& scene);

}  // namespace aif
