// The built-in voices' names, made from their one table (include/aif/builtin_voices.def): the
// registry (src/voices/builtin_voices.cpp) and each voice's name() read voice_names::<name>, the
// palette kPaper; the config's blocks voices.<name> come from the same table.
#pragma once

#include <array>
#include <string_view>

namespace aif::voice_names {

// voice_names::goal == "goal", and so on for every line of the table.
#define AIF_VOICE(Struct, name, paper) inline constexpr char name[] = #name;
#include "aif/builtin_voices.def"
#undef AIF_VOICE

// Every built-in voice, in the table's order (the registry's).
#define AIF_VOICE(Struct, name, paper) std::string_view(#name),
inline constexpr std::array kBuiltin{
#include "aif/builtin_voices.def"
};
#undef AIF_VOICE

// The paper's five, in the order of planner.voices' default (the order of the sum J).
#define AIF_PAPER_VOICE_true(name) std::string_view(#name),
#define AIF_PAPER_VOICE_false(name)
#define AIF_VOICE(Struct, name, paper) AIF_PAPER_VOICE_##paper(name)
inline constexpr std::array kPaper{
#include "aif/builtin_voices.def"
};
#undef AIF_VOICE
#undef AIF_PAPER_VOICE_true
#undef AIF_PAPER_VOICE_false
static_assert(kPaper.size() == 5, "the paper has five voices (sec 9)");

}  // namespace aif::voice_names
