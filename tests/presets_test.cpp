// The shipped presets (presets/*.yaml): each loads and prints, an unknown name is one clear
// line, and `paper` really switches every addition of ours off (src/io/additions.hpp).
#include <gtest/gtest.h>

#include <string>

#include "io/additions.hpp"
#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/presets.hpp"

namespace aif {
namespace {

TEST(Presets, EachLoadsValidatesAndPrints) {
  ASSERT_EQ(preset_names(), (std::vector<std::string>{"paper", "default", "navigator"}));
  for (const std::string& name : preset_names()) {
    Config c;
    ASSERT_NO_THROW(apply_preset(name, c)) << name;
    EXPECT_NO_THROW(validate_config(c, "preset " + name)) << name;
    EXPECT_FALSE(config_to_yaml(c).empty());
  }
  Config d;
  apply_preset("default", d);
  EXPECT_EQ(config_to_yaml(d), config_to_yaml(Config{})) << "default is the built-in defaults";
}

TEST(Presets, UnknownNameIsOneLine) {
  Config c;
  try {
    apply_preset("papper", c);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "--preset papper: unknown preset; did you mean paper? (expected one of paper, default, navigator)");
  }
}

TEST(Presets, PaperSwitchesEveryAdditionOff) {
  Config paper;
  apply_preset("paper", paper);
  const std::string printed = config_to_yaml(paper);
  ASSERT_FALSE(additions().empty());
  for (const Addition& a : additions()) {
    // Setting the key to the paper's value changes nothing: paper has it already.
    Config set = paper;
    apply_config_override(std::string(a.key) + "=" + a.paper_value, set);
    EXPECT_EQ(config_to_yaml(set), printed) << a.key << " is not " << a.paper_value << " in paper";
    // And the default or the navigator agent has it on (otherwise it is no addition).
    bool on_somewhere = false;
    for (const char* preset : {"default", "navigator"}) {
      Config on;
      apply_preset(preset, on);
      Config off = on;
      apply_config_override(std::string(a.key) + "=" + a.paper_value, off);
      on_somewhere = on_somewhere || config_to_yaml(off) != config_to_yaml(on);
    }
    EXPECT_TRUE(on_somewhere) << a.key << " is off in default and navigator too";
  }
}

// The world's settings (docs/presets.md, "The world"): paper runs in PyBullet's world, the
// others in the built-in one.
TEST(Presets, PaperRunsInPyBulletsWorld) {
  Config paper;
  apply_preset("paper", paper);
  EXPECT_EQ(paper.world.rays, RayBackend::kBullet);
  EXPECT_FALSE(paper.world.object_starts_asleep);
  EXPECT_FALSE(paper.world.fan_by_rotation);
  for (const char* name : {"default", "navigator"}) {
    Config c;
    apply_preset(name, c);
    EXPECT_EQ(c.world.rays, RayBackend::kExact) << name;
    EXPECT_TRUE(c.world.object_starts_asleep) << name;
    EXPECT_TRUE(c.world.fan_by_rotation) << name;
  }
}

}  // namespace
}  // namespace aif
