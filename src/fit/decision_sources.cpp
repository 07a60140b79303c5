#include "aif/fit/decision_sources.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <nlohmann/json.hpp>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/eval/runner.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"
#include "fit/choices.hpp"
#include "fit/csv_table.hpp"
#include "fit/replay.hpp"

namespace aif::fit {

namespace fs = std::filesystem;

namespace {

Decisions run_folder_decisions(const fs::path& dir, const std::vector<std::string>& voices, int episode) {
  const fs::path cand = dir / "candidates.csv", steps_path = dir / "steps.csv";
  if (!present(cand))
    throw InputError(dir.string() + ": no candidates.csv: the run needs aif run --log-candidates");
  if (!present(steps_path)) throw InputError(dir.string() + ": no steps.csv");
  const CsvTable steps = read_csv_table(steps_path);
  const size_t s_step = steps.column("step"), s_commit = steps.column("commitment");
  // commitment is written on the planner's steps only (empty where a routine or an outside
  // choice acted), so "new" is a fresh decision of the planner.
  std::map<long long, bool> fresh;  // step -> a fresh decision
  for (size_t r = 0; r < steps.rows.size(); ++r) fresh[steps.integer(r, s_step)] = steps.rows[r][s_commit] == "new";
  const CsvTable c = read_csv_table(cand);
  const size_t c_step = c.column("step"), c_cand = c.column("candidate"), c_chosen = c.column("chosen");
  std::vector<size_t> cols;
  for (const std::string& v : voices) cols.push_back(c.column("raw_" + v));
  Decisions out(voices);
  std::vector<double> rows;
  size_t r = 0;
  while (r < c.rows.size()) {
    const long long step = c.integer(r, c_step);
    const auto it = fresh.find(step);
    if (it == fresh.end()) throw InputError(c.where(r) + ": step " + std::to_string(step) + " is not in steps.csv");
    rows.clear();
    long long chosen = -1;
    size_t count = 0;
    for (; r < c.rows.size() && c.integer(r, c_step) == step; ++r, ++count) {
      if (c.integer(r, c_cand) != static_cast<long long>(count))
        throw InputError(c.where(r) + ": candidate: expected " + std::to_string(count) + " (the candidates of a step in order)");
      for (size_t col : cols) rows.push_back(c.number(r, col));
      const long long ch = c.integer(r, c_chosen);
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

// The planner's own fresh decisions, or (a baseline) its choices under the planner as an
// observer.
FolderDecisions eval_folder_decisions(const fs::path& dir, const Config& config, const std::vector<std::string>& voices,
                                      int first_episode) {
  const eval::EvalSpec spec = eval_spec(dir, config);
  const std::vector<eval::EpisodeMetrics> episodes = eval::read_episodes((dir / "episodes.jsonl").string());
  if (episodes.empty()) throw InputError((dir / "episodes.jsonl").string() + ": no episodes");
  const bool planner = config.controller.kind == ControllerKind::kActiveInference;
  FolderDecisions out;
  out.decisions = Decisions(voices);
  out.source = "rerun";
  out.controller = planner ? "planner" : to_string(config.controller.kind);
  int id = first_episode;
  for (const eval::EpisodeMetrics& m : episodes) {
    const Scene scene = eval::episode_scene(spec, m.index);
    Episode episode(config, scene, m.seed);
    episode.set_observer(!planner);
    if (config.calibration.enabled) episode.calibrate();
    const std::string where = dir.string() + ": episode " + std::to_string(m.index);
    while (!episode.done()) {
      const StepRecord& r = episode.step();
      ++out.steps;
      take_choice(episode, r, voices, id, where, "", out);
    }
    if (episode.steps_taken() != m.steps)
      throw InputError(where + ": ran " + std::to_string(episode.steps_taken()) + " steps again, episodes.jsonl says " +
                       std::to_string(m.steps) + " (another build or config)");
    ++id;
  }
  out.episodes = id - first_episode;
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
  if (!eval_run && !present(dir / "candidates.csv") && !replayable(dir))
    throw InputError(folder + ": neither candidates.csv nor what a replay needs (steps.csv, scene.yaml, "
                     "summary.json): run it again with aif run --log-candidates");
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

FolderDecisions folder_decisions(const std::string& folder, const Config& config,
                                 const std::vector<std::string>& voices, int first_episode) {
  const fs::path dir(folder);
  if (present(dir / "run.json")) return eval_folder_decisions(dir, config, voices, first_episode);
  if (present(dir / "candidates.csv")) {
    FolderDecisions out;
    out.decisions = run_folder_decisions(dir, voices, first_episode);
    out.episodes = 1;
    out.source = "candidates";
    out.controller = "planner";
    return out;
  }
  return replay_run_folder(dir, config, voices, first_episode);
}

}  // namespace aif::fit
