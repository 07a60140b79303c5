// Floor plans as scenes (include/aif/floorplan.hpp): small plans written by hand in each format,
// with the boxes each must give worked out by hand, the format's quirks (doors on walls, walls
// drawn in collinear pieces, pixels, a slanted wall, a door narrower than the robot, an empty
// file, a truncated line), the placement of home and the object, and `aif scene import`.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/floorplan.hpp"
#include "aif/scene_io.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

using testing::error_of;

void expect_box(const Obstacle& o, std::array<double, 2> center, std::array<double, 2> size, double yaw_deg = 0.0) {
  EXPECT_NEAR(o.center[0], center[0], 1e-9);
  EXPECT_NEAR(o.center[1], center[1], 1e-9);
  EXPECT_NEAR(o.size[0], size[0], 1e-9);
  EXPECT_NEAR(o.size[1], size[1], 1e-9);
  EXPECT_NEAR(o.yaw_deg, yaw_deg, 1e-9);
}

ImportedScene to_scene(const FloorPlan& plan, uint64_t seed = 0, double min_path = 3.0) {
  PlacementOptions p;
  p.seed = seed;
  p.min_path = min_path;
  return floorplan_to_scene(plan, Config{}, FloorPlanOptions{}, p, "plan");
}

// ---- R2V: pixels, y down, walls and doors as centre lines ----

// Two rooms, 8 x 4 m at 50 px/m, the wall between them drawn in two pieces split at y = 120 px
// and a 1 m door (y 100-150 px) across the split; a toilet; a room label.
const std::string kTwoRooms =
    "0\t0\t400\t0\twall\t1\t1\n"
    "400\t0\t400\t200\twall\t1\t1\n"
    "0\t200\t400\t200\twall\t1\t1\n"
    "0\t0\t0\t200\twall\t1\t1\n"
    "200\t0\t200\t120\twall\t1\t1\n"
    "200\t120\t200\t200\twall\t1\t1\n"
    "200\t100\t200\t150\tdoor\t1\t1\n"
    "20\t20\t70\t45\ttoilet\t1\t1\n"
    "120\t160\t150\t180\tbedroom\t1\t1\n";

FloorPlanOptions at_50_px_per_m() {
  FloorPlanOptions o;
  o.px_per_m = 50.0;
  return o;
}

// By hand: the walls' centre lines span 8 x 4 m; the room is inside the outer walls' inner faces,
// 7.9 x 3.9 m from (0.05, 0.05). The middle wall (x = 4 m, 3.95 in the room) runs y -0.05..4.05 m
// (half its thickness past its ends) less the door at y 1..2 m (y_m = (200 - y_px) / 50): pieces
// -0.05..1 and 2..4.05, in the room and clipped to it 0..0.95 and 1.95..3.9. The outer walls are
// the room's own. The toilet, x 20-70 px, y 20-45 px: x 0.4-1.4 m, y 3.1-3.6 m, in the room
// 0.35-1.35, 3.05-3.55.
void expect_two_rooms(const Scene& s) {
  EXPECT_DOUBLE_EQ(s.width, 7.9);
  EXPECT_DOUBLE_EQ(s.height, 3.9);
  ASSERT_EQ(s.obstacles.size(), 3u);
  expect_box(s.obstacles[0], {3.95, 0.475}, {0.1, 0.95});
  expect_box(s.obstacles[1], {3.95, 2.925}, {0.1, 1.95});
  expect_box(s.obstacles[2], {0.85, 3.3}, {1.0, 0.5});
  EXPECT_DOUBLE_EQ(s.obstacles[2].height, 0.6);
}

TEST(FloorPlanR2V, WallsLoseTheirDoorsAndTheOutlineIsTheRoomsOwnWalls) {
  const FloorPlan plan = read_r2v(kTwoRooms, "two.txt", at_50_px_per_m());
  EXPECT_EQ(plan.doors, 1);
  EXPECT_EQ(plan.furniture, 1);
  EXPECT_EQ(plan.narrow_doors_closed, 0);
  const ImportedScene s = to_scene(plan);
  expect_two_rooms(s.scene);
  EXPECT_GE(s.path_length, 3.0);
  EXPECT_EQ(s.walls, 2);
  EXPECT_EQ(s.furniture, 1);
  // Whole millimetres print as the decimals they are.
  EXPECT_NE(scene_to_yaml(s.scene).find("{center: [3.95, 0.475], size: [0.1, 0.95], height: 0.5"), std::string::npos)
      << scene_to_yaml(s.scene);
}

TEST(FloorPlanR2V, TheMedianDoorGivesTheScale) {
  FloorPlanOptions o;
  o.door_width = 1.0;  // the one door is 50 px: 50 px/m
  expect_two_rooms(to_scene(read_r2v(kTwoRooms, "two.txt", o)).scene);
  o.door_width = 0.5;  // 100 px/m: every length halves
  const Scene half = to_scene(read_r2v(kTwoRooms, "two.txt", o), 0, 1.0).scene;
  EXPECT_DOUBLE_EQ(half.width, 3.9);
  expect_box(half.obstacles[0], {1.95, 0.225}, {0.1, 0.45});
}

TEST(FloorPlanR2V, JitteredAndOverlappingPiecesOfOneWallMerge) {
  // The second piece 1 px off the line at one end, and a third piece overlapping both.
  std::string plan = kTwoRooms;
  plan.replace(plan.find("200\t120\t200\t200"), 15, "200\t120\t201\t200");
  plan += "200 60 200 130 wall 1 1\n";
  expect_two_rooms(to_scene(read_r2v(plan, "jitter.txt", at_50_px_per_m())).scene);
}

TEST(FloorPlanR2V, ADoorNarrowerThanTheRobotIsShutOrRefused) {
  // A 0.3 m door (15 px) low on the middle wall: the wall stays whole there.
  const std::string plan = kTwoRooms + "200 170 200 185 door 1 1\n";
  const FloorPlan closed = read_r2v(plan, "narrow.txt", at_50_px_per_m());
  EXPECT_EQ(closed.narrow_doors_closed, 1);
  EXPECT_EQ(closed.doors, 1);
  expect_two_rooms(to_scene(closed).scene);
  FloorPlanOptions refuse = at_50_px_per_m();
  refuse.narrow_doors = NarrowDoors::kRefuse;
  EXPECT_EQ(error_of([&] { read_r2v(plan, "narrow.txt", refuse); }),
            "narrow.txt:10: a door 0.3 m wide, narrower than the robot (0.4 m); --narrow-doors close leaves such "
            "doors shut");
}

TEST(FloorPlanR2V, ASlantedWallIsARotatedBox) {
  // From (300, 0) to (400, 100) px: (6, 4) to (8, 2) m, direction 135 degrees, sqrt(8) = 2.828 m
  // long and half a thickness past each end: 2.928 m; its middle (7, 3), in the room (6.95, 2.95).
  const std::string plan = "0 0 400 0 wall 1 1\n400 0 400 200 wall 1 1\n0 200 400 200 wall 1 1\n"
                           "0 0 0 200 wall 1 1\n300 0 400 100 wall 1 1\n";
  const FloorPlan p = read_r2v(plan, "slant.txt", at_50_px_per_m());
  EXPECT_EQ(p.slanted_edges, 1);
  const Scene s = to_scene(p).scene;
  ASSERT_EQ(s.obstacles.size(), 1u);
  expect_box(s.obstacles[0], {6.95, 2.95}, {2.928, 0.1}, 135.0);
}

TEST(FloorPlanR2V, TheOutsideOfAnLShapedOutlineIsABoxAndItsEntranceLeadsNowhere) {
  // An L, 8 x 4 m at 50 px/m, without its corner x 4-8 m, y 2-4 m (x 200-400 px, y 0-100 px), and
  // an entrance door x 5-6 m on the wall y = 2 m that faces the outside.
  const std::string plan = "0 0 200 0 wall 1 1\n200 0 200 100 wall 1 1\n200 100 400 100 wall 1 1\n"
                           "400 100 400 200 wall 1 1\n400 200 0 200 wall 1 1\n0 200 0 0 wall 1 1\n"
                           "250 100 300 100 door 1 1\n";
  const FloorPlan p = read_r2v(plan, "l.txt", at_50_px_per_m());
  EXPECT_EQ(p.doors, 1);
  const Scene s = to_scene(p, 0, 2.0).scene;
  // In the room (from (0.05, 0.05), 7.9 x 3.9 m): the wall x = 3.95 from y 1.9 to the top; the wall
  // y = 1.95 from x 3.9 less the door (x 4.95-5.95); the outside: x 4.05-8.1 m, y 2.05-4.1 m
  // beyond those walls' faces (to the grid's edge, past the outer walls), in the room
  // x 4.0-7.9, y 2.0-3.9.
  ASSERT_EQ(s.obstacles.size(), 4u);
  expect_box(s.obstacles[0], {3.95, 2.9}, {0.1, 2.0});
  expect_box(s.obstacles[1], {4.425, 1.95}, {1.05, 0.1});
  expect_box(s.obstacles[2], {6.925, 1.95}, {1.95, 0.1});
  expect_box(s.obstacles[3], {5.95, 2.95}, {3.9, 1.9});
}

TEST(FloorPlanR2V, BadFilesAreRefusedWithTheLine) {
  const FloorPlanOptions o = at_50_px_per_m();
  EXPECT_EQ(error_of([&] { read_r2v("", "empty.txt", o); }),
            "empty.txt: no walls (expected lines \"x1 y1 x2 y2 wall 1 1\")");
  EXPECT_EQ(error_of([&] { read_r2v("0 0 400 0 wall 1 1\n200 100 200\n", "cut.txt", o); }),
            "cut.txt:2: expected x1 y1 x2 y2 category (and two numbers), got \"200 100 200\"");
  EXPECT_EQ(error_of([&] { read_r2v("0 0 4OO 0 wall 1 1\n", "typo.txt", o); }),
            "typo.txt:1: expected a number of pixels for x2, got \"4OO\"");
  EXPECT_NE(error_of([&] { read_r2v("0 0 400 0 window 1 1\n", "w.txt", o); }).find("w.txt:1: unknown category \"window\""),
            std::string::npos);
  EXPECT_EQ(error_of([&] { read_r2v("0 0 400 0 wall 1 1\n", "nodoor.txt", FloorPlanOptions{}); }),
            "nodoor.txt: no doors to take the scale from (--door-width); give --px-per-m");
}

TEST(FloorPlanR2V, HomeAndObjectAreInTheLargestRegion) {
  // A wall without a door at x = 6 m: the left room (6 m wide) is the larger.
  const std::string plan = "0 0 400 0 wall 1 1\n400 0 400 200 wall 1 1\n0 200 400 200 wall 1 1\n"
                           "0 0 0 200 wall 1 1\n300 0 300 200 wall 1 1\n";
  const FloorPlan p = read_r2v(plan, "split.txt", at_50_px_per_m());
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const ImportedScene s = to_scene(p, seed);
    EXPECT_LT(s.scene.home[0], 5.95) << seed;
    EXPECT_LT(s.scene.object[0], 5.95) << seed;
    EXPECT_GE(s.path_length, 3.0) << seed;
  }
}

// ---- HouseExpo: the free space's outline in metres ----

std::string houseexpo(const std::string& verts) {
  return "{\"id\": \"t\", \"room_num\": 1, \"bbox\": {\"min\": [0, 0], \"max\": [1, 1]}, \"verts\": " + verts +
         ", \"room_category\": {\"indoor\": [[0, 0, 1, 1]]}}";
}

TEST(FloorPlanHouseExpo, ARectangleIsAnEmptyRoomMovedToTheOrigin) {
  const FloorPlan p = read_houseexpo(houseexpo("[[-3, -2], [3, -2], [3, 2], [-3, 2]]"), "r.json", {});
  EXPECT_TRUE(p.boxes.empty());
  const Scene s = to_scene(p).scene;
  EXPECT_DOUBLE_EQ(s.width, 6.0);
  EXPECT_DOUBLE_EQ(s.height, 4.0);
  EXPECT_TRUE(s.obstacles.empty());
}

TEST(FloorPlanHouseExpo, WhatLiesOutsideTheOutlineIsABox) {
  // An L: the bounding box's corner [3, 6] x [3, 5] is outside it.
  const FloorPlan p = read_houseexpo(houseexpo("[[0, 0], [6, 0], [6, 3], [3, 3], [3, 5], [0, 5]]"), "l.json", {});
  ASSERT_EQ(p.boxes.size(), 1u);
  expect_box(p.boxes[0], {4.5, 4.0}, {3.0, 2.0});
}

TEST(FloorPlanHouseExpo, AWallNotchIsAThinBoxAndItsGapADoor) {
  // A notch 0.2 m thick from the bottom to y = 3 of a 8 x 4 m plan: a 1 m doorway above it.
  const FloorPlan p = read_houseexpo(
      houseexpo("[[0, 0], [3.9, 0], [3.9, 3], [4.1, 3], [4.1, 0], [8, 0], [8, 4], [0, 4]]"), "n.json", {});
  ASSERT_EQ(p.boxes.size(), 1u);
  expect_box(p.boxes[0], {4.0, 1.5}, {0.2, 3.0});
  const ImportedScene s = to_scene(p);
  EXPECT_GE(s.path_length, 3.0);
}

TEST(FloorPlanHouseExpo, AWallOfNoThicknessGetsTheWallThickness) {
  // The polygon runs up x = 4 to y = 3 and back: a wall with floor on both sides, drawn twice.
  const FloorPlan p =
      read_houseexpo(houseexpo("[[0, 0], [4, 0], [4, 3], [4, 0], [8, 0], [8, 4], [0, 4], [0, 0]]"), "z.json", {});
  ASSERT_EQ(p.boxes.size(), 1u);
  expect_box(p.boxes[0], {4.0, 1.5}, {0.1, 3.1});
  // In the room it is clipped at the floor's edge: y 0..3.05.
  expect_box(to_scene(p).scene.obstacles[0], {4.0, 1.525}, {0.1, 3.05});
}

TEST(FloorPlanHouseExpo, ASlantedEdgeIsAStaircaseOnTheWallsSide) {
  // The corner cut by (4, 2)-(2, 4), steps of 1 m: grid lines x, y = 0, 2, 3, 4. The cells the edge
  // passes through ([3, 4] x [2, 3] and [2, 3] x [3, 4]) and the one beyond it are wall; the cell
  // [2, 3] x [2, 3], which it only touches at a corner, is floor. Row by row: [3, 4] x [2, 3], then
  // [2, 4] x [3, 4].
  FloorPlanOptions o;
  o.step = 1.0;
  const FloorPlan p = read_houseexpo(houseexpo("[[0, 0], [4, 0], [4, 2], [2, 4], [0, 4]]"), "s.json", o);
  EXPECT_EQ(p.slanted_edges, 1);
  ASSERT_EQ(p.boxes.size(), 2u);
  expect_box(p.boxes[0], {3.5, 2.5}, {1.0, 1.0});
  expect_box(p.boxes[1], {3.0, 3.5}, {2.0, 1.0});
}

TEST(FloorPlanHouseExpo, TooManyStepsAreRefused) {
  FloorPlanOptions o;
  o.step = 0.01;
  const FloorPlan p = read_houseexpo(houseexpo("[[0, 0], [12, 0], [0, 12]]"), "fine.json", o);
  const std::string e = error_of([&] { to_scene(p); });
  EXPECT_NE(e.find("boxes; a scene holds at most 1000 (slanted walls: a coarser --step makes fewer)"), std::string::npos)
      << e;
}

TEST(FloorPlanHouseExpo, BadFilesAreRefused) {
  EXPECT_EQ(error_of([] { read_houseexpo("", "e.json", {}); }),
            "e.json: empty file (expected a HouseExpo plan: a JSON object with verts)");
  EXPECT_EQ(error_of([] { read_houseexpo("{\"verts\": [[0, 0], [6, 0]", "cut.json", {}); }).rfind("cut.json: not JSON: ", 0),
            0u);
  EXPECT_EQ(error_of([] { read_houseexpo("{\"id\": \"x\"}", "nv.json", {}); }),
            "nv.json: expected a HouseExpo plan (a JSON object with verts), got no verts");
  EXPECT_EQ(error_of([] { read_houseexpo(houseexpo("[[0, 0], [6, 0], [6]]"), "v.json", {}); }),
            "v.json: verts[2]: expected [x, y] in metres, got [6]");
  EXPECT_EQ(error_of([] { read_houseexpo(houseexpo("[[0, 0], [6, 0], [0, 0]]"), "two.json", {}); }),
            "two.json: verts: a polygon needs 3 corners or more, got 2");
}

// ---- Placement ----

TEST(FloorPlanPlacement, TheSeedDecidesAndMinPathIsKept) {
  const FloorPlan p = read_r2v(kTwoRooms, "two.txt", at_50_px_per_m());
  const Scene a = to_scene(p, 1).scene, b = to_scene(p, 1).scene, c = to_scene(p, 2).scene;
  EXPECT_EQ(scene_to_yaml(a), scene_to_yaml(b));
  EXPECT_NE(scene_to_yaml(a), scene_to_yaml(c));
  EXPECT_GE(to_scene(p, 0, 6.0).path_length, 6.0);
  const std::string e = error_of([&] { to_scene(p, 0, 50.0); });
  EXPECT_EQ(e.rfind("plan: no home and object a path of --min-path 50 m apart in the largest free region", 0), 0u) << e;
  EXPECT_EQ(error_of([&] { to_scene(read_r2v(kTwoRooms, "two.txt", FloorPlanOptions{.px_per_m = 0.5}), 0); }),
            "plan: the plan is 799.9 x 399.9 m; a room is at most 100 m a side (check the scale: --px-per-m, "
            "--door-width)");
}

// ---- aif scene import ----

class SceneImportCli : public testing::CliFixture {
 protected:
  SceneImportCli() : CliFixture("aif_scene_import_") {}
  void write(const std::string& name, const std::string& text) {
    testing::fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
  }
};

TEST_F(SceneImportCli, AFolderOfPlansBecomesAFolderOfScenesThatEvalRuns) {
  write("plans/a.txt", kTwoRooms);
  write("plans/sub/b.txt", kTwoRooms + "200 170 200 185 door 1 1\n");
  const std::string args = "scene import --format r2v --px-per-m 50 " + (dir_ / "plans").string() + " --out ";
  const testing::CliResult r = run(args + (dir_ / "scenes").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::file_names(dir_ / "scenes"), (std::vector<std::string>{"a.yaml", "sub_b.yaml"}));
  const std::string b = testing::slurp(dir_ / "scenes" / "sub_b.yaml");
  EXPECT_NE(b.find("doors cut 1, narrower than the robot and shut 1"), std::string::npos) << b;
  for (const char* f : {"a.yaml", "sub_b.yaml"}) {
    const testing::CliResult check = run("scene check " + (dir_ / "scenes" / f).string());
    EXPECT_EQ(check.status, 0) << check.err;
  }
  // The same seed, the same bytes.
  ASSERT_EQ(run(args + (dir_ / "again").string()).status, 0);
  EXPECT_EQ(testing::slurp(dir_ / "again" / "a.yaml"), testing::slurp(dir_ / "scenes" / "a.yaml"));
  const testing::CliResult eval =
      run("eval --quiet --max-steps 20 --scenes " + (dir_ / "scenes").string() + " --out " + (dir_ / "run").string());
  EXPECT_EQ(eval.status, 0) << eval.err;
}

TEST_F(SceneImportCli, ARefusedPlanWritesNothingUnlessSkipped) {
  write("plans/a.txt", kTwoRooms);
  write("plans/b.txt", "0 0 400 0 wall 1 1\n200 100 200\n");
  const std::string args = "scene import --format r2v --px-per-m 50 " + (dir_ / "plans").string() + " --out " +
                           (dir_ / "scenes").string();
  const testing::CliResult r = run(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "aif: " + (dir_ / "plans" / "b.txt").string() +
                       ":2: expected x1 y1 x2 y2 category (and two numbers), got \"200 100 200\"\n");
  EXPECT_FALSE(testing::fs::exists(dir_ / "scenes"));
  const testing::CliResult skipped = run(args + " --skip-refused");
  EXPECT_EQ(skipped.status, 0) << skipped.err;
  EXPECT_EQ(skipped.err.rfind("aif: warning: ", 0), 0u) << skipped.err;
  EXPECT_EQ(testing::file_names(dir_ / "scenes"), (std::vector<std::string>{"a.yaml"}));
}

TEST_F(SceneImportCli, OnePlanBecomesOneFileAndHouseExpoTakesNoScale) {
  write("h.json", houseexpo("[[0, 0], [3.9, 0], [3.9, 3], [4.1, 3], [4.1, 0], [8, 0], [8, 4], [0, 4]]"));
  const testing::CliResult r =
      run("scene import --format houseexpo " + (dir_ / "h.json").string() + " --out " + (dir_ / "h.yaml").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(run("scene check " + (dir_ / "h.yaml").string()).status, 0);
  const testing::CliResult scale = run("scene import --format houseexpo --px-per-m 50 " + (dir_ / "h.json").string() +
                                       " --out " + (dir_ / "x.yaml").string());
  EXPECT_EQ(scale.status, 2);
  EXPECT_EQ(scale.err, "aif: --px-per-m: houseexpo plans are in metres; the scale options are for r2v\n");
  EXPECT_FALSE(testing::fs::exists(dir_ / "x.yaml"));
}

}  // namespace
}  // namespace aif
