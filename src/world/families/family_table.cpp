// The room families' table (see family.hpp): one line per family, in the order of RoomFamily.
#include <array>

#include "world/families/family.hpp"

namespace aif::families {

namespace {

// clang-format off
const std::array<FamilySpec, 7> kFamilies = {{
    // id, generator, narrowest door, own size, smallest own size, own size text,
    // longer and shorter side at least (m), what it draws itself
    {RoomFamily::kFurnished,  draw_furnished,   0.0,              false, {0.0, 0.0},   "", 0.0, 0.0, ""},
    {RoomFamily::kDivider,    draw_divider,     kDividerDoor.min, false, {0.0, 0.0},   "", 3.0, 2.0, "furniture (one or two boxes a side)"},
    {RoomFamily::kZigzag,     draw_zigzag,      kZigzagDoor.min,  false, {0.0, 0.0},   "", 4.5, 2.0, "walls and no furniture"},
    {RoomFamily::kUtrap,      draw_utrap,       0.0,              false, {0.0, 0.0},   "", 5.0, 5.0, "furniture (one or two boxes)"},
    {RoomFamily::kCorridor,   draw_corridor,    kAlcoveDoor.min,  true,  {8.0, 2.96},  "8-10 m long, 2.96-4.24 m deep", 0.0, 0.0, "walls and no furniture"},
    {RoomFamily::kNarrowDoor, draw_narrow_door, kNarrowDoor.min,  false, {0.0, 0.0},   "", 3.0, 2.0, "furniture (one or two boxes a side)"},
    {RoomFamily::kHouse,      draw_house,       kHouseDoor.min,   true,  {9.0, 9.0},   "9-12 m a side", 0.0, 0.0, "furniture (up to two boxes a room)"},
}};
// clang-format on

}  // namespace

const FamilySpec& family_spec(RoomFamily family) {
  for (const FamilySpec& f : kFamilies)
    if (f.id == family) return f;
  return kFamilies[0];
}

}  // namespace aif::families
