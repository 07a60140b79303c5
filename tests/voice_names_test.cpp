// The built-in voices' names come from one table (include/aif/builtin_voices.def, read through
// src/voices/voice_names.hpp): the registry, each voice's name(), the config blocks
// voices.<name>, planner.voices' default and the palette's colours all list exactly its voices.
#include "voices/voice_names.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "aif/config_io.hpp"
#include "io/palette.hpp"
#include "aif/voice_registry.hpp"

namespace aif {
namespace {

std::vector<std::string> strings(const auto& names) { return {names.begin(), names.end()}; }

TEST(VoiceNames, TheRegistryRegistersEveryNameInItsOrder) {
  EXPECT_EQ(builtin_voices().names(), strings(voice_names::kBuiltin));
  const Config config;
  for (const std::string& name : builtin_voices().names())
    EXPECT_EQ(builtin_voices().make(name, config)->name(), name);
}

TEST(VoiceNames, ThePlannersDefaultIsThePapersFive) {
  EXPECT_EQ(Config{}.planner.voices, strings(voice_names::kPaper));
  EXPECT_EQ(Config{}.planner.voices,
            (std::vector<std::string>{"goal", "safety", "epistemic", "efficiency", "memory"}));
}

TEST(VoiceNames, EveryVoiceHasAConfigBlockAndEveryBlockAVoice) {
  std::set<std::string> blocks;
  for (const std::string& key : config_keys()) {
    if (key.rfind("voices.", 0) != 0) continue;
    blocks.insert(key.substr(7, key.find('.', 7) - 7));
  }
  EXPECT_EQ(blocks, (std::set<std::string>(voice_names::kBuiltin.begin(), voice_names::kBuiltin.end())));
  const std::vector<std::string> keys = config_keys();
  const std::set<std::string> all(keys.begin(), keys.end());
  for (const std::string_view name : voice_names::kBuiltin)
    for (const char* field : {".enabled", ".weight"})
      EXPECT_TRUE(all.count("voices." + std::string(name) + field)) << name << field;
}

TEST(VoiceNames, ThePapersFiveHaveThePalettesColours) {
  for (size_t k = 0; k < voice_names::kPaper.size(); ++k)
    EXPECT_EQ(render::palette::voice_color(voice_names::kPaper[k]), render::palette::kVoice[k])
        << voice_names::kPaper[k];
  EXPECT_EQ(render::palette::voice_color("safety"), (render::palette::Rgb{0.89f, 0.10f, 0.11f}));
}

}  // namespace
}  // namespace aif
