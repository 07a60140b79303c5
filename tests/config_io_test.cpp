// Config YAML: exact round trip of the printed config, partial files, --set overrides, and the
// one-line error message for each kind of bad input.
#include "aif/config_io.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

// Writes `text` to a fresh file in the test temp dir and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "config_io_test_" + name;
  std::ofstream(path) << text;
  return path;
}

using aif::testing::error_of;

// A config that differs from the defaults in every kind of field, including values whose
// decimal form is long (1/3, 0.1 + 0.2), tiny (exponent form) and negative zero.
Config unusual_config() {
  Config c;
  c.world.dt = 0.1 + 0.2;
  c.world.substeps = 7;
  c.plant.params.a_v = 1.0 / 3.0;
  c.plant.collision = CollisionMode::kRay;
  c.controller.kind = ControllerKind::kReactive;
  c.sensing.rays = 31;
  c.map.logodds_free = -1e-7;
  c.model.initial.d_turn = 0.123456789012345;
  c.model.adapt = false;
  c.voices.memory.enabled = false;
  c.escape.reverse_v = -0.0;
  c.primitives.forward = {0.7, -0.1};
  c.task.place_at_home = true;
  c.planner.voices = {"memory", "goal"};
  c.random_scene.clutter_max = 0.3;
  return c;
}

TEST(ConfigIo, DefaultConfigIsValid) { EXPECT_NO_THROW(validate_config(Config{})); }

TEST(ConfigIo, PrintsOneThirtiethExactly) {
  EXPECT_NE(config_to_yaml(Config{}).find("dt: 0.03333333333333333 "), std::string::npos);
}

TEST(ConfigIo, RoundTripRestoresEveryEntry) {
  // Load the printed defaults over an unusual config and the printed unusual config over the
  // defaults: both must come back exactly (printing is exact, so equal text means equal fields).
  const std::string defaults = config_to_yaml(Config{});
  const std::string unusual = config_to_yaml(unusual_config());
  ASSERT_NE(defaults, unusual);

  Config a = unusual_config();
  load_config_file(write_temp("defaults.yaml", defaults), a);
  EXPECT_EQ(config_to_yaml(a), defaults);

  Config b;
  load_config_file(write_temp("unusual.yaml", unusual), b);
  EXPECT_EQ(config_to_yaml(b), unusual);
  EXPECT_EQ(b.world.dt, 0.1 + 0.2);
  EXPECT_EQ(b.plant.params.a_v, 1.0 / 3.0);
  EXPECT_EQ(b.plant.collision, CollisionMode::kRay);
  EXPECT_EQ(b.controller.kind, ControllerKind::kReactive);
  EXPECT_EQ(b.map.logodds_free, -1e-7);
  EXPECT_FALSE(b.model.adapt);
  EXPECT_TRUE(std::signbit(b.escape.reverse_v));
  EXPECT_EQ(b.primitives.forward[1], -0.1);
}

TEST(ConfigIo, PrintedYamlHasEveryKeyOnceWithAComment) {
  const std::string text = config_to_yaml(Config{});
  // The leaves of the printed YAML, as dotted keys, are exactly config_keys() in order.
  std::vector<std::string> leaves;
  const auto walk = [&](auto&& self, const YAML::Node& node, const std::string& prefix) -> void {
    for (const auto& item : node) {
      const std::string key =
          prefix.empty() ? item.first.Scalar() : prefix + "." + item.first.Scalar();
      if (item.second.IsMap()) {
        self(self, item.second, key);
      } else {
        leaves.push_back(key);
      }
    }
  };
  walk(walk, YAML::Load(text), "");
  EXPECT_EQ(leaves, config_keys());

  // Every line holding a value ends in a "# ..." comment.
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line.back() == ':') continue;
    EXPECT_NE(line.find("  # "), std::string::npos) << line;
  }
}

TEST(ConfigIo, KeysAreUniqueAndFlattened) {
  const std::vector<std::string> keys = config_keys();
  EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size());
  for (const char* k :
       {"world.dt", "plant.a_v", "plant.collision", "model.initial.a_v", "model.min.d_turn",
        "model.max.b_w", "voices.goal.weight", "primitives.forward", "primitives.reverse"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
  }
  for (const std::string& k : keys) EXPECT_EQ(k.find("params"), std::string::npos) << k;
}

TEST(ConfigIo, PartialFileOverridesOnlyItsKeys) {
  Config c;
  load_config_file(write_temp("partial.yaml", "plant:\n  a_v: 0.9\nvoices:\n  goal: {weight: 3}\n"),
                   c);
  EXPECT_EQ(c.plant.params.a_v, 0.9);
  EXPECT_EQ(c.voices.goal.weight, 3.0);
  Config expected;
  expected.plant.params.a_v = 0.9;
  expected.voices.goal.weight = 3.0;
  EXPECT_EQ(config_to_yaml(c), config_to_yaml(expected));
}

TEST(ConfigIo, EmptyAndCommentOnlyFilesChangeNothing) {
  for (const char* text : {"", "# nothing here\n", "plant:\n"}) {
    Config c;
    load_config_file(write_temp("empty.yaml", text), c);
    EXPECT_EQ(config_to_yaml(c), config_to_yaml(Config{})) << text;
  }
}

TEST(ConfigIo, BadFileLeavesConfigUntouched) {
  Config c;
  EXPECT_THROW(load_config_file(write_temp("half.yaml", "plant: {a_v: 0.9, b_v: abc}\n"), c),
               InputError);
  EXPECT_EQ(c.plant.params.a_v, Config{}.plant.params.a_v);
}

struct BadInput {
  std::string yaml;
  std::string message;  // expected after "<path>: "
};

TEST(ConfigIo, BadFilesGiveOneLineNamingFileAndKey) {
  const std::vector<BadInput> cases = {
      {"plant: {a_v: abc}", "plant.a_v: expected a number in [0, 1.5], got \"abc\""},
      {"plant: {a_v: \"0.9\"}", "plant.a_v: expected a number in [0, 1.5], got \"0.9\""},
      {"plant: {a_v: 2}", "plant.a_v: expected a number in [0, 1.5], got 2"},
      {"plant: {a_v: -0.1}", "plant.a_v: expected a number in [0, 1.5], got -0.1"},
      {"plant: {a_v: .nan}", "plant.a_v: expected a finite number in [0, 1.5], got .nan"},
      {"plant: {a_v: -.inf}", "plant.a_v: expected a finite number in [0, 1.5], got -.inf"},
      {"plant: {a_v: nan}", "plant.a_v: expected a number in [0, 1.5], got \"nan\""},
      {"plant: {a_v: [1]}", "plant.a_v: expected a number in [0, 1.5], got [1]"},
      {"plant: {a_v: }", "plant.a_v: expected a number in [0, 1.5], got nothing"},
      {"plant: {a_v: 0.9, a_v: 0.8}", "plant.a_v: given twice"},
      {"plant: {foo: 1}", "plant.foo: unknown key"},
      {"plants: {a_v: 1}", "plants: unknown key"},
      {"plant: {params: {a_v: 1}}", "plant.params: unknown key"},
      {"voices:\n  goal:\n    wieght: 1\n", "voices.goal.wieght: unknown key"},
      {"plant: 3", "plant: expected a map of plant.* entries, got 3"},
      {"world: {dt: 0}", "world.dt: expected a number in (0, 1], got 0"},
      {"sensing: {rays: 17.5}", "sensing.rays: expected an integer in [1, 1024], got 17.5"},
      {"sensing: {rays: 0}", "sensing.rays: expected an integer in [1, 1024], got 0"},
      {"map: {cells: 99999999999999999999}",
       "map.cells: expected an integer in [2, 4096], got 99999999999999999999"},
      {"model: {adapt: 1}", "model.adapt: expected true or false, got 1"},
      {"model: {adapt: yes}", "model.adapt: expected true or false, got \"yes\""},
      {"model: {initial: {a_v: x}}", "model.initial.a_v: expected a number in [0, 1.5], got \"x\""},
      {"plant: {collision: line}", "plant.collision: expected one of sweep|ray, got \"line\""},
      {"primitives: {forward: [1, 0, 0]}",
       "primitives.forward: expected a list [v_cmd, omega_cmd] of two numbers in [-10, 10], got "
       "[1, 0, 0]"},
      {"primitives: {forward: [1, x]}",
       "primitives.forward: expected a list [v_cmd, omega_cmd] of two numbers in [-10, 10], got "
       "[1, \"x\"]"},
      {"primitives: {forward: 1}",
       "primitives.forward: expected a list [v_cmd, omega_cmd] of two numbers in [-10, 10], got 1"},
      {"controller: {kind: Random}",
       "controller.kind: expected one of aif|reactive|random|frontier|coverage, got \"Random\""},
      {"planner: {voices: goal}", "planner.voices: expected a list of 1 to 64 names, got \"goal\""},
      {"planner: {voices: []}", "planner.voices: expected a list of 1 to 64 names, got []"},
      {"planner: {voices: [goal, 1.5]}",
       "planner.voices: expected a list of 1 to 64 names, got [\"goal\", 1.5]"},
      {"planner: {voices: [goal, \"a b\"]}",
       "planner.voices: expected a list of 1 to 64 names, got [\"goal\", \"a b\"]"},
      {"random_scene: {obstacles: -1}",
       "random_scene.obstacles: expected an integer in [0, 200], got -1"},
      {"random_scene: {min_gap: -0.5}", "random_scene.min_gap: expected a number >= 0, got -0.5"},
      {"random_scene: {narrow_gap: 0}", "random_scene.narrow_gap: expected a number > 0, got 0"},
      {"random_scene: {clutter: .inf}",
       "random_scene.clutter: expected a finite number in [0, 0.6], got .inf"},
      {"random_scene: 3", "random_scene: expected a map of random_scene.* entries, got 3"},
      {"- 1\n- 2\n", "expected a map of config sections, got [1, 2]"},
      {"plant:\n  a_v: 0.9\n b_v: 1\n", "malformed YAML at line 3, column 2: end of map not found"},
      {"plant: {a_v: 0.9", "malformed YAML at line 1"},
  };
  for (const BadInput& c : cases) {
    const std::string path = write_temp("bad.yaml", c.yaml);
    Config config;
    const std::string message = error_of([&] { load_config_file(path, config); });
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "yaml: " << c.yaml << "\nmessage: " << message;
    EXPECT_NE(message.find(c.message), std::string::npos)
        << "yaml: " << c.yaml << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ConfigIo, MissingFileIsReported) {
  const std::string path = ::testing::TempDir() + "config_io_test_does_not_exist.yaml";
  Config c;
  EXPECT_EQ(error_of([&] { load_config_file(path, c); }), path + ": cannot open file");
}

TEST(ConfigIo, SetOverridesOneEntry) {
  Config c;
  apply_config_override("plant.a_v=0.9", c);
  apply_config_override(" plant.b_v = 1.2 ", c);
  apply_config_override("plant.collision=ray", c);
  apply_config_override("model.adapt=false", c);
  apply_config_override("sensing.rays=33", c);
  apply_config_override("primitives.forward=[0.5, 0.1]", c);
  apply_config_override("planner.voices=[memory, goal]", c);
  apply_config_override("controller.kind=random", c);
  apply_config_override("random_scene.obstacles=8", c);
  EXPECT_EQ(c.plant.params.a_v, 0.9);
  EXPECT_EQ(c.plant.params.b_v, 1.2);
  EXPECT_EQ(c.plant.collision, CollisionMode::kRay);
  EXPECT_FALSE(c.model.adapt);
  EXPECT_EQ(c.sensing.rays, 33);
  EXPECT_EQ(c.primitives.forward, (std::array<double, 2>{0.5, 0.1}));
  EXPECT_EQ(c.planner.voices, (std::vector<std::string>{"memory", "goal"}));
  EXPECT_EQ(c.controller.kind, ControllerKind::kRandom);
  EXPECT_EQ(c.random_scene.obstacles, 8);
}

TEST(ConfigIo, SetEntryNamesItsSource) {
  // A command-line shortcut (--obstacles 8) sets its key with its own name in the message.
  Config c;
  set_config_entry("random_scene.obstacles", "8", "--obstacles", c);
  EXPECT_EQ(c.random_scene.obstacles, 8);
  EXPECT_EQ(error_of([&] { set_config_entry("random_scene.obstacles", "x", "--obstacles", c); }),
            "--obstacles: random_scene.obstacles: expected an integer in [0, 200], got x");
  EXPECT_EQ(error_of([&] { set_config_entry("random_scene.nope", "1", "--nope", c); }),
            "--nope: random_scene.nope: unknown key (`aif config` lists them all)");
  EXPECT_EQ(c.random_scene.obstacles, 8);
}

TEST(ConfigIo, SectionChecksOnlyItsKeys) {
  Config c;
  c.world.dt = -1.0;
  EXPECT_NO_THROW(validate_config_section(c, "random_scene", "random scene"));
  c.random_scene.dead_ends = 9;
  EXPECT_EQ(error_of([&] { validate_config_section(c, "random_scene", "random scene"); }),
            "random scene: random_scene.dead_ends: expected an integer in [0, 4], got 9");
}

TEST(ConfigIo, AListOfNamesPrintsAsAFlowListWithoutMovingTheComments) {
  Config c;
  c.planner.voices = {"goal", "safety", "epistemic", "efficiency", "memory", "a_much_longer_name"};
  const std::string text = config_to_yaml(c);
  EXPECT_NE(text.find("\n  voices: [goal, safety, epistemic, efficiency, memory, a_much_longer_name]"
                      "  # "),
            std::string::npos);
  // The column of the other comments is the one without the list.
  EXPECT_NE(text.find("\n  horizon: 5                      # "), std::string::npos) << text;
}

TEST(ConfigIo, BadSetGivesOneLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plant.a_v=abc", "--set plant.a_v: expected a number in [0, 1.5], got abc"},
      {"plant.a_v=9", "--set plant.a_v: expected a number in [0, 1.5], got 9"},
      {"plant.a_v=", "--set plant.a_v: expected a number in [0, 1.5], got nothing"},
      {"plant.a_v", "--set plant.a_v: expected key=value"},
      {"plant.foo=1", "--set plant.foo: unknown key"},
      {"plant=1", "--set plant: unknown key"},
      {"primitives.forward=[1,", "--set primitives.forward: malformed YAML at line 1"},
      {"model.adapt=maybe", "--set model.adapt: expected true or false, got maybe"},
  };
  for (const auto& [assignment, expected] : cases) {
    Config c;
    const std::string message = error_of([&] { apply_config_override(assignment, c); });
    EXPECT_EQ(message.rfind(expected, 0), 0u) << assignment << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(ConfigIo, ValidateChecksRangesOfCodeBuiltConfigs) {
  const std::vector<std::pair<void (*)(Config&), std::string>> cases = {
      {[](Config& c) { c.world.dt = -1.0; },
       "cfg: world.dt: expected a number in (0, 1], got -1.0"},
      {[](Config& c) { c.robot.radius = std::nan(""); },
       "cfg: robot.radius: expected a finite number in (0, 2], got .nan"},
      {[](Config& c) { c.sensing.rays = 0; },
       "cfg: sensing.rays: expected an integer in [1, 1024], got 0"},
      {[](Config& c) { c.plant.collision = static_cast<CollisionMode>(7); },
       "cfg: plant.collision: expected one of sweep|ray, got 7"},
      {[](Config& c) { c.controller.kind = static_cast<ControllerKind>(-1); },
       "cfg: controller.kind: expected one of aif|reactive|random|frontier|coverage, got -1"},
      {[](Config& c) { c.planner.voices.clear(); },
       "cfg: planner.voices: expected a list of 1 to 64 names, got []"},
      {[](Config& c) { c.random_scene.flush_fraction = 1.5; },
       "cfg: random_scene.flush_fraction: expected a number in [0, 1], got 1.5"},
      {[](Config& c) { c.map.cells = 1; },
       "cfg: map.cells: expected an integer in [2, 4096], got 1"},
      {[](Config& c) {
         c.primitives.reverse = {-20.0, 0.0};
       },
       "cfg: primitives.reverse: expected a list [v_cmd, omega_cmd] of two numbers in [-10, 10], "
       "got [-20.0, 0.0]"},
      {[](Config& c) {
         c.map.logodds_min = 0.0;
         c.map.logodds_max = 0.0;
       },
       "cfg: map.logodds_min: expected less than map.logodds_max (0), got 0"},
      {[](Config& c) { c.model.initial.a_v = 0.995; },
       "cfg: model.initial.a_v: expected a value in [model.min.a_v, model.max.a_v] = [0.5, 0.99], "
       "got 0.995"},
      {[](Config& c) {
         c.model.min.b_w = 3.5;
         c.model.max.b_w = 3.0;
       },
       "cfg: model.min.b_w: expected at most model.max.b_w (3), got 3.5"},
      {[](Config& c) { c.sensing.touch_range = 5.0; },
       "cfg: sensing.touch_range: expected less than sensing.range (4), got 5"},
      {[](Config& c) { c.grasp.finger_open_gap = 0.05; },
       "cfg: grasp.finger_open_gap: expected more than object.size (0.08), got 0.05"},
  };
  for (const auto& [change, expected] : cases) {
    Config c;
    change(c);
    EXPECT_EQ(error_of([&] { validate_config(c, "cfg"); }), expected);
  }
}

}  // namespace
}  // namespace aif
