// What every room family shares (include/aif/random_scene.hpp): one draw of a room from the
// room's random stream, the rounding that makes the printed YAML read back bit for bit, the
// margins that keep home and the object (with the square they may jitter to) free, the checks a
// furniture box must pass, and the oracle's reachability check that accepts or rejects the draw.
// A family's generator (one per file beside this one) fills a RoomDraw; any check that fails
// rejects the whole draw, and random_scene() draws again from the same stream.
#pragma once

#include <array>
#include <vector>

#include "aif/config.hpp"
#include "aif/math.hpp"
#include "aif/rng.hpp"
#include "aif/scene.hpp"

namespace aif::families {

// x rounded to a multiple of 1 / per_unit; dividing the integer count by per_unit gives the
// double nearest to the decimal, so it prints short ("3.066", not "3.0660000000000003").
double round_to(double x, double per_unit);
inline double mm(double x) { return round_to(x, 1000.0); }

// A box this close to a wall is flush against it (m).
constexpr double kFlushTol = 1e-9;

// A box with the group it belongs to: the boxes of one group (a wall with its doors, a U) touch
// each other on purpose and are not held to min_gap among themselves.
struct Placed {
  Obstacle box;
  int group = 0;
};

// An axis-aligned part of the room (m).
struct Rect {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

class RoomDraw {
 public:
  // A fresh room of `width` x `height` (the family's size) drawn from `rng`.
  RoomDraw(const Config& config, Rng& rng, double width, double height);

  const RandomSceneConfig& p;  // the knobs
  Rng& rng;
  Scene scene;                 // room size set; home, object and obstacles as drawn
  double radius = 0.2;         // the robot's (m)
  // Home and the object may jitter by +/- task.jitter on each axis: that whole square, grown by
  // the robot and the clearance, stays free. Against an axis-aligned wall the square's half
  // width is the jitter (wall_margin); against a yawed box its half diagonal (place_margin).
  double place_margin = 0.0, wall_margin = 0.0;
  std::vector<Placed> placed;
  int next_group = 0;
  Vec2 home, object;
  double clutter = 0.0;  // furnished: the floor fraction to cover, drawn once per room seed

  // A family that draws its own room size sets it first.
  void set_size(double width, double height);

  double width() const { return scene.width; }
  double height() const { return scene.height; }
  Rect room() const { return {0.0, 0.0, scene.width, scene.height}; }

  // A point of `r` at least `margin` from its sides, rounded to the millimetre.
  Vec2 random_point(const Rect& r, double margin);
  // Sets home and the object (nominal, as the scene file holds them).
  void set_home_and_object(Vec2 h, Vec2 o);

  // Adds `parts` as one new group (a wall with its doors, a U); returns the group.
  int add_group(const std::vector<Obstacle>& parts);
  // Does `pt` keep `margin` from every box placed so far?
  bool clear_of_placed(Vec2 pt, double margin) const;

  // Is `o` (of `group`) an acceptable addition: inside the room, each wall either flush or at
  // least min_gap away, every other group's box at least min_gap away (`narrow_with` may be as
  // close as narrow_gap), and home and the object clear?
  bool acceptable(const Obstacle& o, int group, int narrow_with = -1, bool narrow_wall = false) const;

  // A furniture box of about `area` (m^2): aspect 1-3, sides 0.2 m to half the room, 0.4-0.9 m
  // high, unplaced.
  Obstacle furniture_box(double area);
  // Axis-aligned against one of the room's four walls (drawn), touching it, its centre along
  // the wall within `region`; false when `region` does not touch that wall.
  bool place_flush(Obstacle& o, const Rect& region);
  // Tries to place a box of about `area` with its centre in `region`: flush against a room
  // wall with probability `flush_fraction` (a wall `region` does not touch fails the try),
  // else at a random yaw. A box that finds no place in a round of tries is shrunk (its area by
  // a fifth), a few rounds. True when placed (as a group of its own).
  bool place_furniture(double area, const Rect& region, double flush_fraction);

  // Moves the boxes into the scene and checks, with the oracle for the robot grown by
  // `path_margin`, that home and the object are free and joined by a path.
  bool finish(double path_margin);
};

// Furniture boxes against the room walls or at random yaws; the attempt at most this often.
inline constexpr int kPlacementTries = 60;
inline constexpr int kShrinkRounds = 3;

// The three thin walls of a U centred at `c`, its axis at `yaw_deg` pointing from the centre
// out of the opening: the back wall across the axis, the two arms along it (reaching half a wall
// thickness into the back wall, so the three overlap). `inner` is the opening's width, `depth`
// the arms' length, `wall` the thickness (m).
std::vector<Obstacle> u_walls(Vec2 c, double yaw_deg, double inner, double depth, double wall);

}  // namespace aif::families
