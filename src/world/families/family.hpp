// The room families (random_scene.family): each family's generator and what it needs of the
// knobs and the robot. random_scene.cpp validates the knobs and runs the draws through this
// table; each generator lives in its own file beside this one.
#pragma once

#include <array>

#include "aif/config.hpp"
#include "world/families/room_draw.hpp"

namespace aif::families {

// The widths the families draw their doors from (m), uniform, in steps of 2 mm.
struct DoorRange {
  double min = 0.0, max = 0.0;
};
inline constexpr DoorRange kDividerDoor{0.8, 1.0};
inline constexpr DoorRange kNarrowDoor{0.6, 0.7};
inline constexpr DoorRange kZigzagDoor{0.8, 1.0};
inline constexpr DoorRange kAlcoveDoor{0.8, 1.0};  // corridor: into each alcove
inline constexpr DoorRange kHouseDoor{0.75, 1.0};

struct FamilySpec {
  RoomFamily id;
  // One draw of a room into `d` (its size already the keys' width x height, or the family's
  // own); false rejects the draw.
  bool (*draw)(RoomDraw& d);
  // The narrowest door or opening the family builds on purpose (m; 0: none). The oracle checks
  // the path for the robot grown by min(clearance, a quarter of what the door leaves free), so
  // a door the robot fits through is not refused for the clearance the rest of the room keeps.
  double narrowest_door = 0.0;
  // The family draws its own room size (its docs say the range): random_scene.width and height
  // must stay at their defaults. `own_size_min` is the smallest room it draws (m, x by y).
  bool own_size = false;
  std::array<double, 2> own_size_min{0.0, 0.0};
  const char* own_size_text = "";
  // Otherwise the room the keys give must have a longer side and a shorter side of at least:
  double min_long_side = 0.0, min_short_side = 0.0;
  // What the family draws itself, for the one-line error naming a knob it does not read.
  const char* own_text = "";
};

const FamilySpec& family_spec(RoomFamily family);

// What the oracle grows the robot by when it checks a room of config.random_scene.family: the
// clearance, or through the family's narrowest door a quarter of what that door leaves the
// robot, if less (random_scene.cpp).
double path_margin(const Config& config);

// The generators, one per file.
bool draw_furnished(RoomDraw& d);
bool draw_divider(RoomDraw& d);
bool draw_narrow_door(RoomDraw& d);
bool draw_zigzag(RoomDraw& d);
bool draw_utrap(RoomDraw& d);
bool draw_corridor(RoomDraw& d);
bool draw_house(RoomDraw& d);

// How many walls a zigzag room with this longer side has room for (at most).
int zigzag_walls_max(double longer_side);

}  // namespace aif::families
