// The known name nearest to a mistyped one, for the "did you mean" of messages about unknown
// subcommands and config keys: the optimal-string-alignment edit distance (an insertion, a
// deletion, a substitution or a swap of two neighbours each count 1, so "wieght" is 1 from
// "weight").
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace aif {

// The edit distance between a and b (above).
size_t edit_distance(std::string_view a, std::string_view b);

// The name of `known` nearest to `typed`, if it is near enough to be a typo: at most 2 edits,
// and fewer than half of typed's length (so "x" suggests nothing); of two at the same distance
// the first. "" when none is.
std::string nearest_name(std::string_view typed, const std::vector<std::string>& known);

// "; did you mean <name>?" for the nearest name, or "".
std::string did_you_mean(std::string_view typed, const std::vector<std::string>& known);

}  // namespace aif
