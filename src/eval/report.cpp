// `aif report`: find runs, merge their shards, compare them (see include/aif/eval/report.hpp).
#include "aif/eval/report.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/eval/plots.hpp"
#include "aif/eval/runner.hpp"
#include "aif/eval/summary.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"

namespace aif::eval {

namespace fs = std::filesystem;

namespace {

void find_runs(const fs::path& p, int depth, std::vector<fs::path>& out) {
  std::error_code ec;
  if (fs::exists(p / "run.json", ec)) {
    out.push_back(p);
    return;
  }
  if (depth == 0) return;
  std::vector<fs::path> children;
  for (const fs::directory_entry& e : list_folder(p.string()))  // sorted
    if (e.is_directory(ec)) children.push_back(e.path());
  for (const fs::path& c : children) find_runs(c, depth - 1, out);
}

// run.json as aif report uses it: an object with a label, an episode count and the scenes.
nlohmann::ordered_json read_run_json(const fs::path& path) {
  const std::string where = path.string();
  nlohmann::ordered_json id;
  try {
    id = nlohmann::ordered_json::parse(read_file(where));
  } catch (const nlohmann::json::parse_error&) {
    throw InputError(where + ": not JSON");
  } catch (const nlohmann::json::exception&) {  // a number past a double's range (1e999)
    throw InputError(where + ": a number out of range (the file is corrupt)");
  }
  const auto bad = [&](const std::string& what) {
    throw InputError(where + ": not an aif eval run.json (" + what + ")");
  };
  if (!id.is_object()) bad("not an object");
  if (!id.contains("label") || !id["label"].is_string()) bad("label: expected a string");
  if (!id.contains("episodes") || !id["episodes"].is_number_integer() ||
      id["episodes"].get<int64_t>() < 0 || id["episodes"].get<int64_t>() > INT32_MAX)
    bad("episodes: expected a non-negative integer");
  if (id.contains("scenes") && !id["scenes"].is_string()) bad("scenes: expected a string");
  return id;
}

// The same folder, however it is written?
bool same_folder(const std::string& a, const std::string& b) {
  std::error_code ea, eb;
  const fs::path x = fs::weakly_canonical(a, ea), y = fs::weakly_canonical(b, eb);
  if (ea || eb) return fs::path(a).lexically_normal() == fs::path(b).lexically_normal();
  return x == y;
}

std::string slug_of(const std::string& label) {
  std::string s;
  for (char c : label) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) s += static_cast<char>(std::tolower(u));
    else if (!s.empty() && s.back() != '-') s += '-';
  }
  while (!s.empty() && s.back() == '-') s.pop_back();
  return s.empty() ? "run" : s;
}


// A run identity's entries as "key" -> value text, nested objects flattened ("choices.preset",
// "random_scene.clutter"), lists joined by commas; what is not a choice of the run (its label,
// build, shard, paths, the file format, the config's digest: the config itself is compared
// instead) left out, and the clutter range as one entry ("0.3", or "0.04:0.3" as typed).
void flatten(const nlohmann::ordered_json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix + it.key();
    const nlohmann::ordered_json& v = it.value();
    if (v.is_object()) {
      flatten(v, key + ".", out);
      continue;
    }
    std::string text;
    if (v.is_string()) text = v.get<std::string>();
    else if (v.is_number_float()) text = format_double(v.get<double>());
    else if (v.is_array()) {
      for (const auto& e : v) (text += text.empty() ? "" : ",") += e.is_string() ? e.get<std::string>() : e.dump();
      if (text.empty()) text = "none";
    } else text = v.dump();
    out.emplace_back(key, text);
  }
}

std::vector<std::pair<std::string, std::string>> identity_entries(const nlohmann::ordered_json& identity) {
  nlohmann::ordered_json id = comparable_identity(identity);
  for (const char* k : {"format", "label", "shard", "config_digest", "scenes"}) id.erase(k);
  if (id.contains("choices") && id["choices"].is_object()) id["choices"].erase("config_file_fnv1a64");
  std::vector<std::pair<std::string, std::string>> out;
  flatten(id, "", out);
  std::string lo, hi;
  for (const auto& [k, v] : out) {
    if (k == "random_scene.clutter") lo = v;
    if (k == "random_scene.clutter_max") hi = v;
  }
  std::erase_if(out, [](const auto& e) { return e.first == "random_scene.clutter_max"; });
  for (auto& [k, v] : out)
    if (k == "random_scene.clutter" && !hi.empty() && hi != lo) v = lo + ":" + hi;
  return out;
}

// The effective config of a run (its folder's config.yaml) as key -> value text; empty when
// the file is missing or does not load.
std::map<std::string, std::string> config_entries(const std::string& folder) {
  std::map<std::string, std::string> out;
  const fs::path file = fs::path(folder) / "config.yaml";
  std::error_code ec;
  if (!fs::exists(file, ec)) return out;
  Config c;
  try {
    load_config_file(file.string(), c);
  } catch (const InputError&) {
    return out;
  }
  for (const std::string& k : config_keys()) out[k] = config_value_yaml(c, k);
  return out;
}

// "choices.preset" -> "preset", "random_scene.clutter" -> "clutter": the last part of a key
// from the run's choices; a config key as it is.
std::string short_key(const std::string& key) {
  for (const char* prefix : {"choices.", "random_scene."})
    if (key.rfind(prefix, 0) == 0) return key.substr(std::string(prefix).size());
  return key;
}

// Runs with one label on the same scenes (two seeds, two clutter levels, a config file each)
// are named by what differs between them: "aif clutter=0.3", "aif seed=2" (the run's choices
// first, then its effective config); "#2", "#3" only where nothing recorded differs. The legend
// adds the scenes where one label runs on several; the slug (the file name) follows the name.
void name_runs(std::vector<RunGroup>& groups) {
  constexpr size_t kMaxKeys = 3;
  std::map<std::string, std::vector<size_t>> by_name;  // label + scenes
  std::map<std::string, int> label_count;
  for (size_t i = 0; i < groups.size(); ++i) {
    by_name[groups[i].label + "|" + groups[i].identity.value("scenes", std::string())].push_back(i);
    ++label_count[groups[i].label];
  }
  for (auto& [name, members] : by_name) {
    if (members.size() < 2) continue;
    // The keys whose values differ among the members, in the identity's order.
    std::vector<std::vector<std::pair<std::string, std::string>>> entries;
    for (size_t i : members) entries.push_back(identity_entries(groups[i].identity));
    const auto value_of = [](const std::vector<std::pair<std::string, std::string>>& e, const std::string& key) {
      for (const auto& [k, v] : e)
        if (k == key) return v;
      return std::string("-");
    };
    std::vector<std::string> keys;
    for (const auto& e : entries)
      for (const auto& [k, v] : e) {
        if (std::find(keys.begin(), keys.end(), k) != keys.end()) continue;
        for (const auto& other : entries)
          if (value_of(other, k) != value_of(entries.front(), k)) {
            keys.push_back(k);
            break;
          }
      }
    // Nothing in the choices: the effective configs (config files of different content).
    if (keys.empty()) {
      std::vector<std::map<std::string, std::string>> configs;
      for (size_t i : members) configs.push_back(config_entries(groups[i].folders.front()));
      entries.clear();
      for (const auto& c : configs) entries.emplace_back(c.begin(), c.end());
      for (const std::string& k : config_keys())
        for (const auto& c : entries)
          if (value_of(c, k) != value_of(entries.front(), k)) {
            keys.push_back(k);
            break;
          }
    }
    for (size_t m = 0; m < members.size(); ++m) {
      std::string label = groups[members[m]].label;
      for (size_t k = 0; k < std::min(keys.size(), kMaxKeys); ++k)
        label += " " + short_key(keys[k]) + "=" + value_of(entries[m], keys[k]);
      if (keys.size() > kMaxKeys) label += " ...";
      groups[members[m]].label = label;
    }
  }
  std::set<std::string> names, slugs;
  for (RunGroup& g : groups) {
    const std::string scenes = g.identity.value("scenes", std::string());
    const std::string base = g.label;
    std::string label = base;
    for (int k = 2; names.count(label + "|" + scenes); ++k) label = base + " #" + std::to_string(k);
    names.insert(label + "|" + scenes);
    g.label = label;
    const std::string original = g.identity["label"].get<std::string>();
    const bool shared = static_cast<size_t>(label_count[original]) > by_name[original + "|" + scenes].size();
    g.legend = shared ? label + " (" + scenes + ")" : label;
    std::string slug = slug_of(shared ? label + " " + scenes : label);
    for (int k = 2; slugs.count(slug); ++k) slug = slug_of(label) + "-" + std::to_string(k);
    g.slug = slug;
    slugs.insert(slug);
  }
}

}  // namespace

bool same_outcome(const EpisodeMetrics& a, const EpisodeMetrics& b) {
  nlohmann::ordered_json ja = metrics_to_json(a), jb = metrics_to_json(b);
  ja.erase("wall_time_s");
  jb.erase("wall_time_s");
  return ja == jb;
}

std::vector<RunGroup> load_runs(const std::vector<std::string>& paths) {
  std::vector<RunGroup> groups;
  std::map<std::string, size_t> by_identity;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (!fs::is_directory(path, ec)) throw InputError(path + ": not a folder");
    std::vector<fs::path> runs;
    find_runs(path, 3, runs);
    if (runs.empty()) throw InputError(path + ": no aif eval run (run.json) in or below this folder");
    for (const fs::path& run : runs) {
      nlohmann::ordered_json id = read_run_json(run / "run.json");
      // Each shard folder may hold only its own episodes, as --resume checks: an index of
      // another shard means a file copied or edited in.
      Shard shard;
      try {
        shard = parse_shard(id.value("shard", std::string("1/1")));
      } catch (const InputError&) {
        throw InputError((run / "run.json").string() + ": shard: expected K/N with 1 <= K <= N");
      }
      id.erase("shard");
      const std::string key = comparable_identity(id).dump();
      auto [it, fresh] = by_identity.try_emplace(key, groups.size());
      if (fresh) {
        RunGroup g;
        g.identity = id;
        g.label = id["label"].get<std::string>();
        g.expected = id["episodes"].get<int>();
        groups.push_back(std::move(g));
      }
      RunGroup& g = groups[it->second];
      g.folders.push_back(run.string());
      const std::string episodes_file = (run / "episodes.jsonl").string();
      for (EpisodeMetrics& m : read_episodes(episodes_file)) {
        if (m.index < 0 || m.index >= g.expected || !shard.contains(m.index))
          throw InputError(episodes_file + ": episode " + std::to_string(m.index) + " does not belong to this run's shard " +
                           std::to_string(shard.index) + "/" + std::to_string(shard.count));
        g.episodes.push_back(std::move(m));
      }
    }
  }
  for (RunGroup& g : groups) {
    // Merge: one episode per index; identical copies (a shard run twice) are dropped.
    std::stable_sort(g.episodes.begin(), g.episodes.end(),
                     [](const EpisodeMetrics& a, const EpisodeMetrics& b) { return a.index < b.index; });
    std::vector<EpisodeMetrics> merged;
    for (EpisodeMetrics& m : g.episodes) {
      if (!merged.empty() && merged.back().index == m.index) {
        if (same_outcome(merged.back(), m)) ++g.duplicates;
        else g.conflicts.push_back(m.index);
        continue;
      }
      merged.push_back(std::move(m));
    }
    g.episodes = std::move(merged);
  }
  name_runs(groups);
  return groups;
}

nlohmann::ordered_json group_summary(const RunGroup& g) {
  nlohmann::ordered_json id = g.identity;
  id["label"] = g.label;
  nlohmann::ordered_json s = summarize(g.episodes, id, g.expected, 0.0);
  return s;
}

PlotSeries object_entropy_series(const RunGroup& g) {
  PlotSeries s;
  s.label = g.legend;
  size_t n = 0;
  double top = 0.0;  // the run's largest entropy (at most log2 of the cells): the interval's cap
  for (const EpisodeMetrics& m : g.episodes) {
    n = std::max(n, m.object_entropy.size());
    for (const double h : m.object_entropy) top = std::max(top, h);
  }
  std::vector<double> at_step;
  for (size_t k = 0; k < n; ++k) {
    at_step.clear();
    for (const EpisodeMetrics& m : g.episodes)
      if (!m.object_entropy.empty()) at_step.push_back(m.object_entropy[std::min(k, m.object_entropy.size() - 1)]);
    const Estimate e = mean_ci(at_step);
    s.x.push_back(static_cast<double>(k) * kObjectEntropyEvery);
    s.y.push_back(e.mean);
    // An entropy lies between 0 and log2 of the cells: a wide interval of a few episodes is
    // cut there rather than drawn where no belief can be.
    s.lo.push_back(std::max(0.0, e.lo));
    s.hi.push_back(std::min(top, e.hi));
  }
  return s;
}

namespace {

struct Bin {
  std::vector<const EpisodeMetrics*> episodes;
};

// One point of a clutter plot: the episodes' mean clutter, their success rate (Wilson interval)
// and their mean SPL (95% CI; none when no episode has an SPL).
struct ClutterPoint {
  double clutter = 0.0;
  Proportion success;
  bool has_spl = false;
  Estimate spl;
};

ClutterPoint clutter_point(const std::vector<const EpisodeMetrics*>& episodes) {
  ClutterPoint p;
  int wins = 0;
  std::vector<double> spls;
  for (const EpisodeMetrics* m : episodes) {
    p.clutter += m->clutter;
    wins += m->success ? 1 : 0;
    if (std::isfinite(m->spl)) spls.push_back(m->spl);  // undefined without an oracle path
  }
  p.clutter /= static_cast<double>(episodes.size());
  p.success = wilson(wins, static_cast<int>(episodes.size()));
  p.has_spl = !spls.empty();
  if (p.has_spl) p.spl = mean_ci(spls);
  return p;
}

// The points of every group against clutter, and the note the plots carry. Binned by
// o.clutter_bin where the episodes' clutter spreads over more than one bin width and some bin
// keeps at least o.min_bin_episodes episodes (smaller bins are left out, and the note says
// how many episodes that drops); otherwise, as with default random rooms whose clutter is one
// value, one point per run over all its episodes, and the note says why.
std::vector<std::vector<ClutterPoint>> clutter_points(const std::vector<RunGroup>& groups, const ReportOptions& o,
                                                      std::string& note) {
  double lo = 1e300, hi = -1e300;
  int total = 0;
  for (const RunGroup& g : groups)
    for (const EpisodeMetrics& m : g.episodes) {
      lo = std::min(lo, m.clutter);
      hi = std::max(hi, m.clutter);
      ++total;
    }
  const auto per_run = [&] {
    std::vector<std::vector<ClutterPoint>> out;
    for (const RunGroup& g : groups) {
      std::vector<const EpisodeMetrics*> all;
      for (const EpisodeMetrics& m : g.episodes) all.push_back(&m);
      out.push_back(all.empty() ? std::vector<ClutterPoint>{} : std::vector<ClutterPoint>{clutter_point(all)});
    }
    return out;
  };
  const std::string bin = format_double(o.clutter_bin);
  if (total == 0) {
    note = "no episodes";
    return per_run();
  }
  char range[64];
  std::snprintf(range, sizeof range, "%.3f to %.3f", lo, hi);
  if (hi - lo < o.clutter_bin) {
    note = "clutter " + std::string(range) + ": too little spread to bin by " + bin + "; one point per run";
    return per_run();
  }
  std::vector<std::vector<ClutterPoint>> out;
  int dropped = 0, kept = 0;
  for (const RunGroup& g : groups) {
    std::map<int, Bin> bins;
    for (const EpisodeMetrics& m : g.episodes)
      bins[static_cast<int>(std::floor(m.clutter / o.clutter_bin + 1e-9))].episodes.push_back(&m);
    std::vector<ClutterPoint> points;
    for (const auto& [k, b] : bins) {
      if (static_cast<int>(b.episodes.size()) < o.min_bin_episodes) {
        dropped += static_cast<int>(b.episodes.size());
        continue;
      }
      kept += static_cast<int>(b.episodes.size());
      points.push_back(clutter_point(b.episodes));
    }
    out.push_back(std::move(points));
  }
  const std::string fewer = "fewer than " + std::to_string(o.min_bin_episodes) + " episodes";
  if (kept == 0) {
    note = "every bin of " + bin + " holds " + fewer + ": too few to bin; one point per run";
    return per_run();
  }
  if (dropped > 0)
    note = "bins of " + bin + " with " + fewer + " left out (" + std::to_string(dropped) + " of " +
           std::to_string(total) + " episodes)";
  return out;
}

void plot_against_clutter(const std::vector<RunGroup>& groups, const ReportOptions& o) {
  std::string note;
  const auto points = clutter_points(groups, o, note);
  double x_min = 1e300, x_max = -1e300;
  bool binned = false;
  for (const auto& ps : points) {
    binned = binned || ps.size() > 1;
    for (const ClutterPoint& p : ps) {
      x_min = std::min(x_min, p.clutter);
      x_max = std::max(x_max, p.clutter);
    }
  }
  if (x_min > x_max) x_min = 0.1, x_max = 0.1;
  // The axis: at least 0.1 wide, its ends at multiples of 0.05 (the ticks at 0.05, 0.10, ...).
  constexpr double kRound = 0.05;
  double lo = std::floor((x_min - 0.01) / kRound + 1e-9) * kRound, hi = std::ceil((x_max + 0.01) / kRound - 1e-9) * kRound;
  while (hi - lo < 0.1 - 1e-9) lo -= kRound, hi += kRound;
  if (lo < 0.0) hi -= lo, lo = 0.0;
  std::vector<PlotSeries> success, spl_series;
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    PlotSeries s{groups[gi].legend, {}, {}, {}, {}}, q = s;
    for (const ClutterPoint& p : points[gi]) {
      s.x.push_back(p.clutter);
      s.y.push_back(p.success.rate);
      s.lo.push_back(p.success.lo);
      s.hi.push_back(p.success.hi);
      if (!p.has_spl) continue;
      q.x.push_back(p.clutter);
      q.y.push_back(p.spl.mean);
      q.lo.push_back(std::max(0.0, p.spl.lo));
      q.hi.push_back(std::min(1.0, p.spl.hi));
    }
    success.push_back(std::move(s));
    spl_series.push_back(std::move(q));
  }
  PlotSpec spec;
  spec.x_min = lo;
  spec.x_max = hi;
  spec.y_min = 0.0;
  spec.y_max = 1.0;
  spec.note = note;
  spec.dodge = groups.size() > 1 ? std::min(8.0, 40.0 / static_cast<double>(groups.size())) : 0.0;
  spec.x_label = binned ? "clutter (floor fraction covered by furniture; mean of bins " + format_double(o.clutter_bin) +
                              " wide)"
                        : "clutter (floor fraction covered by furniture; mean of the run)";
  spec.title = "Success rate against clutter (95% Wilson intervals)";
  spec.y_label = "success rate";
  write_plot((fs::path(o.out) / "success_vs_clutter").string(), spec, success);
  spec.title = "SPL against clutter (mean, 95% CI)";
  spec.y_label = "SPL";
  write_plot((fs::path(o.out) / "spl_vs_clutter").string(), spec, spl_series);
}

void plot_spl_distribution(const std::vector<RunGroup>& groups, const ReportOptions& o) {
  constexpr int kBins = 20;
  std::vector<PlotSeries> series;
  double y_max = 0.0;
  for (const RunGroup& g : groups) {
    PlotSeries s;
    s.label = g.legend;
    for (int k = 0; k <= kBins; ++k) s.x.push_back(static_cast<double>(k) / kBins);
    s.y.assign(kBins, 0.0);
    int defined = 0;
    for (const EpisodeMetrics& m : g.episodes) {
      if (!std::isfinite(m.spl)) continue;  // no oracle path: no SPL
      const int k = std::clamp(static_cast<int>(m.spl * kBins), 0, kBins - 1);
      s.y[static_cast<size_t>(k)] += 1.0;
      ++defined;
    }
    if (defined > 0)
      for (double& y : s.y) y /= static_cast<double>(defined);
    for (double y : s.y) y_max = std::max(y_max, y);
    series.push_back(std::move(s));
  }
  PlotSpec spec;
  spec.steps = true;
  spec.title = "SPL distribution (failures at 0)";
  spec.x_label = "SPL (success x oracle / max(path, oracle))";
  spec.y_label = "fraction of episodes";
  spec.x_min = 0.0;
  spec.x_max = 1.0;
  spec.x_pad = 0.02;  // the last bin's right edge, at SPL 1, inside the frame
  spec.y_min = 0.0;
  spec.y_max = std::max(0.05, std::ceil(y_max * 1.1 * 20.0) / 20.0);
  write_plot((fs::path(o.out) / "spl_distribution").string(), spec, series);
}

// The object belief's entropy over the steps (task.object_known false), one line per run whose
// episodes kept it: at step t the mean over the run's episodes of the entropy after step t, an
// episode that ended before t counting with its last value (the belief it ended with), and the
// 95% interval of that mean as a band. False, writing nothing, when no run kept it (the paper's
// task: the belief is certain, its entropy 0).
bool plot_object_entropy(const std::vector<RunGroup>& groups, const ReportOptions& o) {
  std::vector<PlotSeries> series;
  double y_max = 1.0, x_max = 1.0;
  int left_out = 0;
  for (const RunGroup& g : groups) {
    PlotSeries s = object_entropy_series(g);
    if (s.x.empty()) {
      ++left_out;
      continue;
    }
    x_max = std::max(x_max, s.x.back());
    for (const double h : s.hi) y_max = std::max(y_max, h);
    series.push_back(std::move(s));
  }
  if (series.empty()) return false;
  PlotSpec spec;
  spec.band = true;
  spec.title = "Object belief entropy over steps (mean, 95% CI)";
  // Short enough to fit above the plot (about 80 characters).
  spec.note = "every " + std::to_string(kObjectEntropyEvery) + "th step; an ended episode keeps its last value" +
              (left_out ? "; " + std::to_string(left_out) + (left_out == 1 ? " run" : " runs") + " with the object known left out"
                        : "");
  spec.x_label = "step";
  spec.y_label = "entropy of P(object place) (bits)";
  spec.x_min = 0.0;
  spec.x_max = x_max;
  spec.y_min = 0.0;
  spec.y_max = std::ceil(y_max);
  write_plot((fs::path(o.out) / "object_entropy").string(), spec, series);
  return true;
}

}  // namespace

std::string write_report(const std::vector<RunGroup>& groups, const ReportOptions& o) {
  std::vector<nlohmann::ordered_json> summaries;
  for (const RunGroup& g : groups) summaries.push_back(group_summary(g));
  std::string md = markdown_table(summaries);
  if (o.by_family || has_several_families(summaries)) md += by_family_section(summaries);
  std::string notes;
  for (const RunGroup& g : groups) {
    if (static_cast<int>(g.episodes.size()) != g.expected)
      notes += "- " + g.label + ": " + std::to_string(g.episodes.size()) + " of " +
               std::to_string(g.expected) + " episodes (shards missing or unfinished)\n";
    if (!g.conflicts.empty())
      notes += "- " + g.label + ": " + std::to_string(g.conflicts.size()) +
               " episodes differ between copies (first " + std::to_string(g.conflicts.front()) +
               "); the first copy is kept\n";
  }
  if (!notes.empty()) md += "\n" + notes;
  if (o.out.empty()) return md;
  // The report's summary.json (and the rest) must not land on a run's own files.
  std::vector<std::string> inputs = o.inputs;
  for (const RunGroup& g : groups) inputs.insert(inputs.end(), g.folders.begin(), g.folders.end());
  for (const std::string& in : inputs)
    if (same_folder(o.out, in))
      throw InputError("--out " + o.out + ": is the input folder " + in +
                       " (the report would overwrite its summary.json); choose another folder");

  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec || !fs::is_directory(o.out))
    throw InputError("--out " + o.out + ": cannot create the report folder" + (ec ? ": " + ec.message() : ""));
  const fs::path out(o.out);
  fs::create_directories(out / "episodes", ec);
  std::string sources;
  for (const RunGroup& g : groups) {
    std::string lines;
    for (const EpisodeMetrics& m : g.episodes) lines += metrics_to_json(m).dump() + "\n";
    AtomicFile f((out / "episodes" / (g.slug + ".jsonl")).string());
    f.write(lines);
    f.commit();
    sources += "- **" + markdown_cell(g.label) + "** (`episodes/" + g.slug + ".jsonl`): ";
    for (size_t k = 0; k < g.folders.size(); ++k) sources += (k ? ", `" : "`") + markdown_cell(g.folders[k]) + "`";
    sources += "\n";
  }
  nlohmann::ordered_json all;
  all["groups"] = summaries;
  {
    AtomicFile f((out / "summary.json").string());
    f.write(all.dump(2) + "\n");
    f.commit();
  }
  bool entropy_plot = false;
  if (o.plots) {
    plot_against_clutter(groups, o);
    plot_spl_distribution(groups, o);
    entropy_plot = plot_object_entropy(groups, o);
  }
  std::string doc = "# aif evaluation report\n\n" + md + "\nRuns and the folders merged into them:\n\n" + sources;
  if (o.plots)
    doc += "\n![success vs clutter](success_vs_clutter.png)\n![SPL vs clutter](spl_vs_clutter.png)\n"
           "![SPL distribution](spl_distribution.png)\n";
  if (entropy_plot) doc += "![object belief entropy](object_entropy.png)\n";
  AtomicFile f((out / "report.md").string());
  f.write(doc);
  f.commit();
  return md;
}

}  // namespace aif::eval
