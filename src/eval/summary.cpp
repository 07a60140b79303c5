// Means with confidence intervals, success rates, summary.json and the Markdown table.
#include "aif/eval/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string_view>

#include "aif/printable.hpp"

namespace aif::eval {

double t_quantile_975(int df) {
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306,
                                 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120,
                                 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
                                 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) df = 1;
  if (df <= 30) return table[df - 1];
  // Cornish-Fisher expansion to second order in 1/df (within 1e-4 for df > 30).
  const double z = 1.959964, z3 = z * z * z, z5 = z3 * z * z;
  const double v = static_cast<double>(df);
  return z + (z3 + z) / (4.0 * v) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * v * v);
}

Estimate mean_ci(std::span<const double> v) {
  Estimate e;
  e.n = static_cast<int>(v.size());
  if (e.n == 0) return e;
  double sum = 0.0;
  for (double x : v) sum += x;
  e.mean = sum / e.n;
  e.lo = e.hi = e.mean;
  if (e.n < 2) return e;
  double ss = 0.0;
  for (double x : v) ss += (x - e.mean) * (x - e.mean);
  e.sd = std::sqrt(ss / (e.n - 1));
  const double half = t_quantile_975(e.n - 1) * e.sd / std::sqrt(static_cast<double>(e.n));
  e.lo = e.mean - half;
  e.hi = e.mean + half;
  return e;
}

Proportion wilson(int k, int n) {
  Proportion p;
  p.n = n;
  p.k = k;
  if (n <= 0) return p;
  const double z = 1.959964, z2 = z * z;
  p.rate = static_cast<double>(k) / n;
  const double denom = 1.0 + z2 / n;
  const double centre = (p.rate + z2 / (2.0 * n)) / denom;
  const double half = z * std::sqrt(p.rate * (1.0 - p.rate) / n + z2 / (4.0 * n * n)) / denom;
  p.lo = std::max(0.0, centre - half);
  p.hi = std::min(1.0, centre + half);
  return p;
}

const std::vector<MetricColumn>& summary_metrics() {
  static const std::vector<MetricColumn> columns = {
      {"spl", [](const EpisodeMetrics& m) { return m.spl; }},
      {"soft_spl", [](const EpisodeMetrics& m) { return m.soft_spl; }},
      {"steps", [](const EpisodeMetrics& m) { return static_cast<double>(m.steps); }},
      {"steps_to_detection",
       [](const EpisodeMetrics& m) {
         return m.steps_to_detection >= 0 ? static_cast<double>(m.steps_to_detection) : NAN;
       }},
      {"path_length_m", [](const EpisodeMetrics& m) { return m.path_length_m; }},
      {"oracle_length_m",
       [](const EpisodeMetrics& m) { return m.oracle_length_m >= 0.0 ? m.oracle_length_m : NAN; }},
      {"blocked_steps", [](const EpisodeMetrics& m) { return static_cast<double>(m.blocked_steps); }},
      {"escapes", [](const EpisodeMetrics& m) { return static_cast<double>(m.escapes); }},
      {"grasp_attempts", [](const EpisodeMetrics& m) { return static_cast<double>(m.grasp_attempts); }},
      {"model_error", [](const EpisodeMetrics& m) { return m.model_error; }},
      {"map_precision", [](const EpisodeMetrics& m) { return m.map_precision; }},
      {"map_recall", [](const EpisodeMetrics& m) { return m.map_recall; }},
      {"clutter", [](const EpisodeMetrics& m) { return m.clutter; }},
  };
  return columns;
}

namespace {

nlohmann::ordered_json estimate_json(const Estimate& e) {
  nlohmann::ordered_json j;
  if (e.n == 0) {  // no episode defines the metric
    j["mean"] = j["sd"] = nullptr;
    j["ci95"] = {nullptr, nullptr};
    return j;
  }
  j["mean"] = e.mean;
  j["sd"] = e.sd;
  j["ci95"] = {e.lo, e.hi};
  return j;
}

}  // namespace

namespace {

// The aggregates of a set of episodes (a run, or one family of it), added to `j`: the success
// rate, episodes without an oracle path, every metric's mean, the reasons.
void add_aggregates(const std::vector<EpisodeMetrics>& episodes, nlohmann::ordered_json& j) {
  const int n = static_cast<int>(episodes.size());
  int k = 0, unreachable = 0;
  std::map<std::string, int> reasons, failures;
  for (const EpisodeMetrics& m : episodes) {
    k += m.success ? 1 : 0;
    unreachable += m.oracle_length_m < 0.0 ? 1 : 0;
    ++reasons[m.reason];
    if (!m.failure.empty()) ++failures[m.failure];
  }
  const Proportion p = wilson(k, n);
  j["success_rate"] = {{"value", p.rate}, {"successes", k}, {"ci95", {p.lo, p.hi}}};
  // Episodes without an oracle path have no oracle length and no SPL: counted here, and left
  // out of those two means (a metric's mean is over the episodes that define it).
  j["oracle_unreachable"] = unreachable;
  nlohmann::ordered_json metrics;
  std::vector<double> values;
  for (const MetricColumn& c : summary_metrics()) {
    values.clear();
    for (const EpisodeMetrics& m : episodes)
      if (const double v = c.get(m); std::isfinite(v)) values.push_back(v);
    metrics[c.key] = estimate_json(mean_ci(values));
  }
  j["metrics"] = metrics;
  nlohmann::ordered_json r = nlohmann::ordered_json::object();
  for (const auto& [reason, count] : reasons) r[reason] = count;
  j["reasons"] = r;
  nlohmann::ordered_json f = nlohmann::ordered_json::object();
  for (const auto& [failure, count] : failures) f[failure] = count;
  j["failures"] = f;
}

}  // namespace

nlohmann::ordered_json summarize(const std::vector<EpisodeMetrics>& episodes,
                                 const nlohmann::ordered_json& run, int expected,
                                 double run_wall_time_s) {
  nlohmann::ordered_json j;
  j["run"] = run;
  const int n = static_cast<int>(episodes.size());
  j["episodes"] = n;
  j["expected"] = expected;
  j["complete"] = n == expected;
  add_aggregates(episodes, j);
  // The same per family, in the order the families first appear (by index: a suite's order).
  std::vector<std::string> order;
  std::map<std::string, std::vector<EpisodeMetrics>> by_family;
  for (const EpisodeMetrics& m : episodes) {
    auto [it, fresh] = by_family.try_emplace(m.family);
    if (fresh) order.push_back(m.family);
    it->second.push_back(m);
  }
  nlohmann::ordered_json families = nlohmann::ordered_json::object();
  for (const std::string& f : order) {
    nlohmann::ordered_json block;
    block["episodes"] = static_cast<int>(by_family[f].size());
    add_aggregates(by_family[f], block);
    families[f] = block;
  }
  j["families"] = families;
  double episode_wall = 0.0;
  for (const EpisodeMetrics& m : episodes) episode_wall += m.wall_time_s;
  nlohmann::ordered_json timing;
  timing["episode_wall_time_s"] = {{"sum", episode_wall}, {"mean", n > 0 ? episode_wall / n : 0.0}};
  timing["run_wall_time_s"] = run_wall_time_s;
  timing["episodes_per_second"] = run_wall_time_s > 0.0 ? n / run_wall_time_s : 0.0;
  j["timing"] = timing;
  return j;
}

namespace {

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, a);
  return buf;
}

double get(const nlohmann::ordered_json& j, std::initializer_list<const char*> path) {
  const nlohmann::ordered_json* p = &j;
  for (const char* key : path) {
    if (!p->is_object() || !p->contains(key)) return NAN;
    p = &(*p)[key];
  }
  return p->is_number() ? p->get<double>() : NAN;
}

std::string mean_pm(const nlohmann::ordered_json& s, const char* key, const char* f) {
  const double mean = get(s, {"metrics", key, "mean"});
  if (std::isnan(mean)) return "n/a";
  const auto& ci = s["metrics"][key]["ci95"];
  const double half = ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number()
                          ? 0.5 * (ci[1].get<double>() - ci[0].get<double>())
                          : 0.0;
  std::string out = fmt(f, mean);
  if (half > 0.0) out += " ± " + fmt(f, half);
  return out;
}

// A mean alone ("n/a" when no episode defines the metric).
std::string mean_of(const nlohmann::ordered_json& s, const char* key, const char* f) {
  const double mean = get(s, {"metrics", key, "mean"});
  return std::isnan(mean) ? "n/a" : fmt(f, mean);
}

}  // namespace

namespace {

// "95.0% [89.1, 98.2]" of a summary or family block.
std::string success_cell(const nlohmann::ordered_json& s) {
  // No episode has finished (a run killed before its first): no rate to give, not "0.0%".
  if (s.contains("episodes") && s["episodes"].is_number() && s["episodes"].get<int>() == 0) return "no episodes";
  const auto& sr = s["success_rate"];
  return fmt("%.1f%%", 100.0 * sr["value"].get<double>()) + " [" +
         fmt("%.1f", 100.0 * sr["ci95"][0].get<double>()) + ", " +
         fmt("%.1f", 100.0 * sr["ci95"][1].get<double>()) + "]";
}

// The metric columns shared by both tables, from SPL to map recall, each cell with its " | ".
std::string metric_cells(const nlohmann::ordered_json& s) {
  return mean_pm(s, "spl", "%.3f") + " | " + mean_pm(s, "path_length_m", "%.1f") + " | " +
         mean_of(s, "oracle_length_m", "%.1f") + " | " + mean_pm(s, "steps", "%.0f") + " | " +
         mean_of(s, "blocked_steps", "%.1f") + " | " + mean_of(s, "escapes", "%.2f") + " | " +
         mean_of(s, "grasp_attempts", "%.2f") + " | " + mean_of(s, "model_error", "%.3f") + " | " +
         mean_of(s, "map_precision", "%.3f") + " | " + mean_of(s, "map_recall", "%.3f");
}

}  // namespace

std::string markdown_cell(std::string_view text) {
  // One line (printable escapes a newline as \n), and no "|" that would end the cell.
  std::string out;
  for (char c : printable(text, 200)) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

namespace {

// The run's label as a table cell.
std::string label_of(const nlohmann::ordered_json& s) {
  const auto& run = s["run"];
  return markdown_cell(run.contains("label") && run["label"].is_string() ? run["label"].get<std::string>() : "?");
}

// The families of the summaries, in the order first seen.
std::vector<std::string> families_of(const std::vector<nlohmann::ordered_json>& summaries) {
  std::vector<std::string> out;
  for (const auto& s : summaries)
    if (s.contains("families"))
      for (auto it = s["families"].begin(); it != s["families"].end(); ++it)
        if (std::find(out.begin(), out.end(), it.key()) == out.end()) out.push_back(it.key());
  return out;
}

}  // namespace

std::string markdown_table(const std::vector<nlohmann::ordered_json>& summaries) {
  std::string out =
      "| run | scenes | episodes | success [95% CI] | SPL | path (m) | oracle (m) | steps | "
      "blocked | escapes | grasps | model err | map P | map R | s/episode |\n"
      "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const auto& s : summaries) {
    const auto& run = s["run"];
    const std::string scenes = markdown_cell(run.contains("scenes") ? run["scenes"].get<std::string>() : "?");
    const int n = s["episodes"].get<int>(), expected = s["expected"].get<int>();
    std::string episodes = std::to_string(n);
    // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
    if (n != expected) (episodes += "/") += std::to_string(expected);
    const double wall = get(s, {"timing", "episode_wall_time_s", "mean"});
    out += "| " + label_of(s) + " | " + scenes + " | " + episodes + " | " + success_cell(s) + " | " +
           metric_cells(s) + " | " + fmt("%.3f", wall) + " |\n";
  }
  return out;
}

bool has_several_families(const std::vector<nlohmann::ordered_json>& summaries) {
  for (const auto& s : summaries)
    if (s.contains("families") && s["families"].size() > 1) return true;
  return false;
}

std::string family_table(const std::vector<nlohmann::ordered_json>& summaries) {
  const std::vector<std::string> families = families_of(summaries);
  // One row per label: runs of one agent on different families (one --scenes random run per
  // family, say) share a row; the first run with a family fills its cell.
  std::vector<std::string> labels;
  std::map<std::string, std::map<std::string, const nlohmann::ordered_json*>> cells;
  for (const auto& s : summaries) {
    const std::string label = label_of(s);
    if (std::find(labels.begin(), labels.end(), label) == labels.end()) labels.push_back(label);
    if (!s.contains("families")) continue;
    for (auto it = s["families"].begin(); it != s["families"].end(); ++it)
      cells[label].try_emplace(it.key(), &it.value());
  }
  std::string out = "| run |";
  for (const std::string& f : families) out += " " + markdown_cell(f) + " |";
  out += "\n|---|";
  for (size_t k = 0; k < families.size(); ++k) out += "--:|";
  out += "\n";
  for (const std::string& label : labels) {
    out += "| " + label + " |";  // label_of's: a cell already
    for (const std::string& f : families) {
      const auto it = cells[label].find(f);
      if (it == cells[label].end()) {
        out += " |";
        continue;
      }
      const nlohmann::ordered_json& b = *it->second;
      ((out += " ") += fmt("%.1f%%", 100.0 * b["success_rate"]["value"].get<double>())) +=
          " / " + mean_of(b, "spl", "%.2f") + " |";
    }
    out += "\n";
  }
  return out;
}

std::string family_blocks(const std::vector<nlohmann::ordered_json>& summaries) {
  std::string out =
      "| family | run | episodes | success [95% CI] | SPL | path (m) | oracle (m) | steps | blocked | "
      "escapes | grasps | model err | map P | map R |\n"
      "|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
  for (const std::string& f : families_of(summaries))
    for (const auto& s : summaries) {
      if (!s.contains("families") || !s["families"].contains(f)) continue;
      const nlohmann::ordered_json& b = s["families"][f];
      out += "| " + markdown_cell(f) + " | " + label_of(s) + " | " + std::to_string(b["episodes"].get<int>()) + " | " +
             success_cell(b) + " | " + metric_cells(b) + " |\n";
    }
  return out;
}

std::string by_family_section(const std::vector<nlohmann::ordered_json>& summaries) {
  return "\nBy family (success rate / mean SPL):\n\n" + family_table(summaries) +
         "\nPer family:\n\n" + family_blocks(summaries);
}

}  // namespace aif::eval
