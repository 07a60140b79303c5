// Voice colours follow the voice's name, not its place in planner.voices: the paper's five from
// the palette, any other a fixed colour derived from its name.
#include "io/palette.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aif::render {
namespace {

TEST(VoicePalette, ThePapersFiveByName) {
  EXPECT_EQ(palette::voice_color("goal"), (palette::Rgb{0.20f, 0.63f, 0.17f}));
  EXPECT_EQ(palette::voice_color("safety"), (palette::Rgb{0.89f, 0.10f, 0.11f}));
  EXPECT_EQ(palette::voice_color("epistemic"), (palette::Rgb{0.12f, 0.47f, 0.71f}));
  EXPECT_EQ(palette::voice_color("efficiency"), (palette::Rgb{1.00f, 0.50f, 0.00f}));
  EXPECT_EQ(palette::voice_color("memory"), (palette::Rgb{0.42f, 0.24f, 0.60f}));
}

TEST(VoicePalette, OtherVoicesGetAStableColourOfTheirOwn) {
  for (const std::string name : {"clearance", "wall_hugging", "prefer_target", ""}) {
    const palette::Rgb c = palette::voice_color(name);
    for (const float x : c) {
      EXPECT_GE(x, 0.0f) << name;
      EXPECT_LE(x, 1.0f) << name;
    }
    for (const palette::Rgb& paper : palette::kVoice) EXPECT_NE(c, paper) << name;
  }
  EXPECT_NE(palette::voice_color("clearance"), palette::voice_color("wall_hugging"));
}

// Views and figures of earlier runs keep their colours only if these never change. By hand, with
// c = v s = 0.85 * 0.55 = 0.4675 and m = v - c = 0.3825: "clearance" hashes (FNV-1a 32) to
// 221 degrees (mod 360), sector 3 (cyan to blue), x = c (1 - |221/60 mod 2 - 1|) = 0.148042,
// colour (m, m + x, m + c); "" is the offset basis 2166136261, 61 degrees, sector 1 (yellow to
// green), x = c (1 - |61/60 - 1|) = 0.459708, colour (m + x, m + c, m).
TEST(VoicePalette, ANamesColourIsItsHashsHue) {
  const auto expect_rgb = [](const std::string& name, palette::Rgb want) {
    const palette::Rgb got = palette::voice_color(name);
    for (size_t k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-6) << name << " channel " << k;
  };
  expect_rgb("clearance", {0.3825f, 0.530542f, 0.85f});
  expect_rgb("", {0.842208f, 0.85f, 0.3825f});
  expect_rgb("wall_hugging", {0.3825f, 0.85f, 0.546125f});  // 141 degrees, sector 2
}

}  // namespace
}  // namespace aif::render
