// Voice colours follow the voice's name, not its place in planner.voices: the paper's five from
// the palette, any other a fixed colour derived from its name.
#include "aif/palette.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aif::render {
namespace {

TEST(VoicePalette, ThePapersFiveByName) {
  for (const auto& [name, rgb] : palette::kVoice)
    EXPECT_EQ(palette::voice_color(name), rgb) << name;
  EXPECT_EQ(palette::voice_color("safety"), (palette::Rgb{0.89f, 0.10f, 0.11f}));
}

TEST(VoicePalette, OtherVoicesGetAStableColourOfTheirOwn) {
  for (const std::string name : {"clearance", "wall_hugging", "prefer_target", ""}) {
    const palette::Rgb c = palette::voice_color(name);
    EXPECT_EQ(c, palette::voice_color(name)) << name;
    for (const float x : c) {
      EXPECT_GE(x, 0.0f) << name;
      EXPECT_LE(x, 1.0f) << name;
    }
    for (const auto& [known, rgb] : palette::kVoice) EXPECT_NE(c, rgb) << name << " vs " << known;
  }
  EXPECT_NE(palette::voice_color("clearance"), palette::voice_color("wall_hugging"));
}

}  // namespace
}  // namespace aif::render
