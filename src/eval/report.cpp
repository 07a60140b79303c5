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
      for (EpisodeMetrics& m : read_episodes((run / "episodes.jsonl").string()))
        g.episodes.push_back(std::move(m));
    }
  }
  std::set<std::string> labels;  // label + scenes: the table shows both
  std::set<std::string> slugs;
  std::map<std::string, int> label_count;
  for (const RunGroup& g : groups) ++label_count[g.label];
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
    // Distinct runs with one label on the same scenes (say two seeds) get "#2", "#3" ...
    const std::string scenes = g.identity.value("scenes", std::string());
    std::string label = g.label;
    for (int k = 2; labels.count(label + "|" + scenes); ++k) label = g.label + " #" + std::to_string(k);
    const bool shared = label_count[g.label] > 1;
    g.label = label;
    labels.insert(label + "|" + scenes);
    g.legend = shared ? label + " (" + scenes + ")" : label;
    std::string slug = slug_of(shared ? label + " " + scenes : label);
    for (int k = 2; slugs.count(slug); ++k) slug = slug_of(label) + "-" + std::to_string(k);
    g.slug = slug;
    slugs.insert(slug);
  }
  return groups;
}

nlohmann::ordered_json group_summary(const RunGroup& g) {
  nlohmann::ordered_json id = g.identity;
  id["label"] = g.label;
  nlohmann::ordered_json s = summarize(g.episodes, id, g.expected, 0.0);
  return s;
}

namespace {

struct Bin {
  double lo = 0.0;
  std::vector<const EpisodeMetrics*> episodes;
};

// Episodes by clutter bin, for every group (bins with too few episodes dropped).
std::vector<std::map<int, Bin>> clutter_bins(const std::vector<RunGroup>& groups, const ReportOptions& o) {
  std::vector<std::map<int, Bin>> out;
  for (const RunGroup& g : groups) {
    std::map<int, Bin> bins;
    for (const EpisodeMetrics& m : g.episodes) {
      const int k = static_cast<int>(std::floor(m.clutter / o.clutter_bin + 1e-9));
      Bin& b = bins[k];
      b.lo = k * o.clutter_bin;
      b.episodes.push_back(&m);
    }
    for (auto it = bins.begin(); it != bins.end();)
      it = static_cast<int>(it->second.episodes.size()) < o.min_bin_episodes ? bins.erase(it) : std::next(it);
    out.push_back(std::move(bins));
  }
  return out;
}

void plot_against_clutter(const std::vector<RunGroup>& groups, const ReportOptions& o) {
  const auto bins = clutter_bins(groups, o);
  double x_min = 1.0, x_max = 0.0;
  for (const auto& b : bins)
    for (const auto& [k, bin] : b) {
      double mean = 0.0;
      for (const EpisodeMetrics* m : bin.episodes) mean += m->clutter;
      mean /= static_cast<double>(bin.episodes.size());
      x_min = std::min(x_min, mean);
      x_max = std::max(x_max, mean);
    }
  if (x_min > x_max) x_min = 0.0, x_max = 0.3;
  const double pad = std::max(0.01, 0.08 * (x_max - x_min));
  std::vector<PlotSeries> success, spl_series;
  for (size_t gi = 0; gi < groups.size(); ++gi) {
    PlotSeries s{groups[gi].legend, {}, {}, {}, {}}, q = s;
    for (const auto& [k, bin] : bins[gi]) {
      double mean_clutter = 0.0;
      int wins = 0;
      std::vector<double> spls;
      for (const EpisodeMetrics* m : bin.episodes) {
        mean_clutter += m->clutter;
        wins += m->success ? 1 : 0;
        if (std::isfinite(m->spl)) spls.push_back(m->spl);  // undefined without an oracle path
      }
      mean_clutter /= static_cast<double>(bin.episodes.size());
      const Proportion p = wilson(wins, static_cast<int>(bin.episodes.size()));
      s.x.push_back(mean_clutter);
      s.y.push_back(p.rate);
      s.lo.push_back(p.lo);
      s.hi.push_back(p.hi);
      if (spls.empty()) continue;
      const Estimate e = mean_ci(spls);
      q.x.push_back(mean_clutter);
      q.y.push_back(e.mean);
      q.lo.push_back(std::max(0.0, e.lo));
      q.hi.push_back(std::min(1.0, e.hi));
    }
    success.push_back(std::move(s));
    spl_series.push_back(std::move(q));
  }
  PlotSpec spec;
  spec.x_min = std::max(0.0, x_min - pad);
  spec.x_max = x_max + pad;
  spec.y_min = 0.0;
  spec.y_max = 1.0;
  spec.x_label = "clutter (floor fraction covered by furniture, binned by " +
                 format_double(o.clutter_bin) + ")";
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
  spec.y_min = 0.0;
  spec.y_max = std::max(0.05, std::ceil(y_max * 1.1 * 20.0) / 20.0);
  write_plot((fs::path(o.out) / "spl_distribution").string(), spec, series);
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
    sources += "- **" + g.label + "** (`episodes/" + g.slug + ".jsonl`): ";
    for (size_t k = 0; k < g.folders.size(); ++k) sources += (k ? ", `" : "`") + g.folders[k] + "`";
    sources += "\n";
  }
  nlohmann::ordered_json all;
  all["groups"] = summaries;
  {
    AtomicFile f((out / "summary.json").string());
    f.write(all.dump(2) + "\n");
    f.commit();
  }
  if (o.plots) {
    plot_against_clutter(groups, o);
    plot_spl_distribution(groups, o);
  }
  std::string doc = "# aif evaluation report\n\n" + md + "\nRuns and the folders merged into them:\n\n" + sources;
  if (o.plots)
    doc += "\n![success vs clutter](success_vs_clutter.png)\n![SPL vs clutter](spl_vs_clutter.png)\n"
           "![SPL distribution](spl_distribution.png)\n";
  AtomicFile f((out / "report.md").string());
  f.write(doc);
  f.commit();
  return md;
}

}  // namespace aif::eval
