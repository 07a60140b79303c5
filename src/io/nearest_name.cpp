#include "aif/nearest_name.hpp"

#include <algorithm>

namespace aif {

size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: the one before last (for swaps), the last, this one.
  std::vector<size_t> before(b.size() + 1), last(b.size() + 1), now(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) last[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    now[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      now[j] = std::min({last[j] + 1, now[j - 1] + 1, last[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) now[j] = std::min(now[j], before[j - 2] + 1);
    }
    std::swap(before, last);
    std::swap(last, now);
  }
  return last[b.size()];
}

std::string nearest_name(std::string_view typed, const std::vector<std::string>& known) {
  // Long inputs are no typos (and would cost length squared): nothing is suggested for them.
  if (typed.empty() || typed.size() > 200) return "";
  const size_t most = std::min<size_t>(2, (typed.size() - 1) / 2);
  std::string best;
  size_t best_distance = most + 1;
  for (const std::string& name : known) {
    if (name == typed) continue;
    const size_t length_gap = name.size() > typed.size() ? name.size() - typed.size() : typed.size() - name.size();
    if (length_gap > most) continue;
    const size_t d = edit_distance(typed, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view typed, const std::vector<std::string>& known) {
  const std::string name = nearest_name(typed, known);
  return name.empty() ? "" : "; did you mean " + name + "?";
}

}  // namespace aif
