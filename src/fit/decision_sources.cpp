#include "aif/fit/decision_sources.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/eval/runner.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"

namespace aif::fit {

namespace fs = std::filesystem;

namespace {

bool present(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

// A CSV file of aif's own writing: a header, then rows of as many fields, every line ending in
// a newline (a missing last newline or a short row means the file was cut off).
struct Csv {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<size_t> lines;  // each row's line number (1-based)

  size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError(path + ": no column " + name);
    return static_cast<size_t>(it - header.begin());
  }
  std::string where(size_t row) const { return path + ":" + std::to_string(lines[row]); }
};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

Csv read_csv(const fs::path& file) {
  Csv csv;
  csv.path = file.string();
  const std::string text = read_file(csv.path);
  if (text.empty()) throw InputError(csv.path + ": empty file");
  if (text.back() != '\n') throw InputError(csv.path + ": truncated (the last line has no end)");
  size_t start = 0, line = 0;
  while (start < text.size()) {
    const size_t end = text.find('\n', start);
    ++line;
    std::vector<std::string> fields = split(text.substr(start, end - start));
    start = end + 1;
    if (line == 1) {
      csv.header = std::move(fields);
      continue;
    }
    if (fields.size() != csv.header.size())
      throw InputError(csv.path + ":" + std::to_string(line) + ": truncated or malformed row: " +
                       std::to_string(fields.size()) + " fields, the header has " + std::to_string(csv.header.size()));
    csv.rows.push_back(std::move(fields));
    csv.lines.push_back(line);
  }
  return csv;
}

double number(const Csv& csv, size_t row, size_t col) {
  const std::string& s = csv.rows[row][col];
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    throw InputError(csv.where(row) + ": " + csv.header[col] + ": expected a number, got '" + s + "'");
  if (!std::isfinite(x))
    throw InputError(csv.where(row) + ": " + csv.header[col] + ": the score is " + s + ", not a finite number");
  return x;
}

long long integer(const Csv& csv, size_t row, size_t col) {
  const std::string& s = csv.rows[row][col];
  long long x = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty())
    throw InputError(csv.where(row) + ": " + csv.header[col] + ": expected an integer, got '" + s + "'");
  return x;
}

Decisions run_folder_decisions(const fs::path& dir, const std::vector<std::string>& voices, int episode) {
  const fs::path cand = dir / "candidates.csv", steps_path = dir / "steps.csv";
  if (!present(cand))
    throw InputError(dir.string() + ": no candidates.csv: the run needs aif run --log-candidates");
  if (!present(steps_path)) throw InputError(dir.string() + ": no steps.csv");
  const Csv steps = read_csv(steps_path);
  const size_t s_step = steps.column("step"), s_commit = steps.column("commitment");
  // commitment is written on the planner's steps only (empty where a routine or an outside
  // choice acted), so "new" is a fresh decision of the planner.
  std::map<long long, bool> fresh;  // step -> a fresh decision
  for (size_t r = 0; r < steps.rows.size(); ++r) fresh[integer(steps, r, s_step)] = steps.rows[r][s_commit] == "new";
  const Csv c = read_csv(cand);
  const size_t c_step = c.column("step"), c_cand = c.column("candidate"), c_chosen = c.column("chosen");
  std::vector<size_t> cols;
  for (const std::string& v : voices) cols.push_back(c.column("raw_" + v));
  Decisions out(voices);
  std::vector<double> rows;
  size_t r = 0;
  while (r < c.rows.size()) {
    const long long step = integer(c, r, c_step);
    const auto it = fresh.find(step);
    if (it == fresh.end()) throw InputError(c.where(r) + ": step " + std::to_string(step) + " is not in steps.csv");
    rows.clear();
    long long chosen = -1;
    size_t count = 0;
    for (; r < c.rows.size() && integer(c, r, c_step) == step; ++r, ++count) {
      if (integer(c, r, c_cand) != static_cast<long long>(count))
        throw InputError(c.where(r) + ": candidate: expected " + std::to_string(count) + " (the candidates of a step in order)");
      for (size_t col : cols) rows.push_back(number(c, r, col));
      const long long ch = integer(c, r, c_chosen);
      if (ch == 1) {
        if (chosen >= 0) throw InputError(c.where(r) + ": chosen: a second chosen candidate of step " + std::to_string(step));
        chosen = static_cast<long long>(count);
      } else if (ch != 0) {
        throw InputError(c.where(r) + ": chosen: expected 0 or 1");
      }
    }
    if (chosen < 0) throw InputError(c.where(r - 1) + ": step " + std::to_string(step) + " has no chosen candidate");
    if (count < 2) throw InputError(c.where(r - 1) + ": step " + std::to_string(step) + " has one candidate only");
    if (it->second) out.add(rows.data(), count, static_cast<size_t>(chosen), episode);
  }
  return out;
}

// The scenes of an eval run, from run.json: what it names, found where its "paths" say.
eval::EvalSpec eval_spec(const fs::path& dir, const Config& config) {
  const std::string run_path = (dir / "run.json").string();
  nlohmann::json run;
  try {
    run = nlohmann::json::parse(read_file(run_path));
  } catch (const nlohmann::json::exception&) {
    throw InputError(run_path + ": not JSON");
  }
  if (!run.is_object() || !run.contains("scenes") || !run["scenes"].is_string())
    throw InputError(run_path + ": not an aif eval run.json (no scenes)");
  const std::string digest = run.value("config_digest", std::string());
  if (digest != eval::config_digest(config))
    throw InputError((dir / "config.yaml").string() + ": is not the config run.json's config_digest names");
  eval::EvalSpec spec;
  spec.config = config;
  spec.seed = run.value("seed", uint64_t{0});
  const std::string scenes = run["scenes"];
  const nlohmann::json paths = run.value("paths", nlohmann::json::object());
  if (scenes == "default" || scenes == "random") {
    spec.scenes = eval::load_scene_set(scenes, config);
  } else if (scenes.rfind("suite ", 0) == 0) {
    std::vector<std::string> families;
    if (run.contains("suite") && run["suite"].contains("families"))
      for (const auto& f : run["suite"]["families"]) families.push_back(f.get<std::string>());
    if (!paths.contains("suite")) throw InputError(run_path + ": the suite's folder is not recorded");
    spec.scenes = eval::load_suite_set(paths["suite"].get<std::string>(), families, config);
  } else {
    if (!paths.contains("scenes")) throw InputError(run_path + ": the scene folder is not recorded");
    spec.scenes = eval::load_scene_set(paths["scenes"].get<std::string>(), config);
    if (run.contains("scene_files")) {
      const auto& files = run["scene_files"];
      if (files.size() != spec.scenes.names.size()) throw InputError(run_path + ": the scene folder has changed since the run");
      for (size_t k = 0; k < files.size(); ++k)
        if (files[k].value("name", std::string()) != spec.scenes.names[k] ||
            files[k].value("fnv1a64", std::string()) != spec.scenes.digests[k])
          throw InputError(run_path + ": scene file " + spec.scenes.names[k] + " has changed since the run");
    }
  }
  return spec;
}

Decisions eval_folder_decisions(const fs::path& dir, const Config& config, const std::vector<std::string>& voices,
                                int first_episode, int* episodes_read) {
  if (config.controller.kind != ControllerKind::kActiveInference)
    throw InputError(dir.string() + ": controller " + to_string(config.controller.kind) +
                     ": the planner made no decisions to fit");
  const eval::EvalSpec spec = eval_spec(dir, config);
  const std::vector<eval::EpisodeMetrics> episodes = eval::read_episodes((dir / "episodes.jsonl").string());
  if (episodes.empty()) throw InputError((dir / "episodes.jsonl").string() + ": no episodes");
  Decisions out(voices);
  int id = first_episode;
  for (const eval::EpisodeMetrics& m : episodes) {
    const Scene scene = eval::episode_scene(spec, m.index);
    Episode episode(config, scene, m.seed);
    if (config.calibration.enabled) episode.calibrate();
    const std::string where = dir.string() + ": episode " + std::to_string(m.index);
    while (!episode.done()) {
      const StepRecord& r = episode.step();
      add_fresh_decision(episode, r, voices, id, where, out);
    }
    if (episode.steps_taken() != m.steps)
      throw InputError(where + ": ran " + std::to_string(episode.steps_taken()) + " steps again, episodes.jsonl says " +
                       std::to_string(m.steps) + " (another build or config)");
    ++id;
  }
  if (episodes_read) *episodes_read = id - first_episode;
  return out;
}

}  // namespace

Config folder_config(const std::string& folder) {
  const fs::path dir(folder);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(folder + ": not a folder");
  const bool eval_run = present(dir / "run.json");
  const bool run = present(dir / "steps.csv") || present(dir / "candidates.csv") || present(dir / "summary.json");
  if (!eval_run && !run) throw InputError(folder + ": neither an aif run nor an aif eval folder");
  if (!eval_run && !present(dir / "candidates.csv"))
    throw InputError(folder + ": no candidates.csv: the run needs aif run --log-candidates");
  if (!present(dir / "config.yaml"))
    throw InputError(folder + ": no config.yaml (the voices' definitions)" +
                     std::string(eval_run ? "" : ": run it again with aif run --log-candidates"));
  Config config;
  load_config_file((dir / "config.yaml").string(), config);
  validate_config(config, (dir / "config.yaml").string());
  return config;
}

std::vector<std::string> voice_definition_keys() {
  std::vector<std::string> out;
  for (const std::string& k : config_keys())
    if (k == "planner.voices" || k.rfind("voices.", 0) == 0) out.push_back(k);
  return out;
}

std::string differing_voice_key(const Config& a, const Config& b) {
  for (const std::string& k : voice_definition_keys())
    if (config_value_yaml(a, k) != config_value_yaml(b, k)) return k;
  return "";
}

std::vector<std::string> enabled_voices(const Config& config) {
  std::vector<std::string> out;
  const ConfigValue listed = config_value(config, "planner.voices");
  const std::vector<std::string> keys = config_keys();
  for (const std::string& v : std::get<std::vector<std::string>>(listed)) {
    bool enabled = true;
    const std::string key = "voices." + v + ".enabled";
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) enabled = std::get<bool>(config_value(config, key));
    if (enabled) out.push_back(v);
  }
  return out;
}

double configured_weight(const Config& config, const std::string& voice) {
  return std::get<double>(config_value(config, "voices." + voice + ".weight"));
}

void add_fresh_decision(const Episode& episode, const StepRecord& r, const std::vector<std::string>& voices,
                        int episode_id, const std::string& where, Decisions& out) {
  if (!r.planned || r.routine || r.commitment != CommitmentReason::kNew) return;
  const Planner& planner = episode.planner();
  const Evaluation& e = planner.last_evaluation();
  std::vector<size_t> index;
  for (const std::string& v : voices) {
    size_t m = 0;
    while (m < planner.voices().size() && planner.voices()[m]->name() != v) ++m;
    if (m == planner.voices().size()) throw InputError(where + ": the planner has no voice " + v);
    index.push_back(m);
  }
  std::vector<double> rows;
  rows.reserve(e.candidates * voices.size());
  for (size_t c = 0; c < e.candidates; ++c)
    for (size_t j = 0; j < index.size(); ++j) {
      const double x = e.raw(c, index[j]);
      if (!std::isfinite(x))
        throw InputError(where + ": step " + std::to_string(r.step) + ": voice " + voices[j] + " scored " +
                         format_double(x) + " for candidate " + std::to_string(c) + ", not a finite number");
      rows.push_back(x);
    }
  out.add(rows.data(), e.candidates, static_cast<size_t>(r.primitive), episode_id);
}

Decisions folder_decisions(const std::string& folder, const Config& config, const std::vector<std::string>& voices,
                           int first_episode, int* episodes_read) {
  const fs::path dir(folder);
  if (present(dir / "run.json")) return eval_folder_decisions(dir, config, voices, first_episode, episodes_read);
  if (episodes_read) *episodes_read = 1;
  return run_folder_decisions(dir, voices, first_episode);
}

}  // namespace aif::fit
