#include "fit/replay.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include <nlohmann/json.hpp>

#include "aif/episode.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"
#include "aif/scene_io.hpp"
#include "fit/choices.hpp"
#include "fit/csv_table.hpp"

namespace aif::fit {

namespace fs = std::filesystem;

namespace {

// What summary.json says of how the episode began and how it went.
struct LoggedRun {
  uint64_t seed = 0;
  bool calibrated = false;
  long long steps = 0;
  double path_length_m = 0.0;
};

LoggedRun logged_run(const fs::path& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file(file.string()));
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() + ": not JSON");
  }
  LoggedRun run;
  try {
    run.seed = j.at("seed").get<uint64_t>();
    run.calibrated = j.at("calibration").at("enabled").get<bool>();
    run.steps = j.at("steps").get<long long>();
    run.path_length_m = j.at("path_length_m").get<double>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() + ": not an aif run's summary.json (seed, calibration, steps, path_length_m)");
  }
  return run;
}

}  // namespace

bool replayable(const fs::path& dir) {
  return present(dir / "steps.csv") && present(dir / "scene.yaml") && present(dir / "summary.json");
}

FolderDecisions replay_run_folder(const fs::path& dir, const Config& config, const std::vector<std::string>& voices,
                                  int episode_id) {
  const LoggedRun run = logged_run(dir / "summary.json");
  const Scene scene = load_scene_file((dir / "scene.yaml").string());
  validate_scene(scene, config, (dir / "scene.yaml").string());
  const CsvTable steps = read_csv_table(dir / "steps.csv");
  const size_t c_step = steps.column("step"), c_x = steps.column("x"), c_y = steps.column("y"),
               c_theta = steps.column("theta"), c_v = steps.column("v_cmd"), c_w = steps.column("omega_cmd"),
               c_policy = steps.column("policy"), c_commit = steps.column("commitment");
  if (static_cast<long long>(steps.rows.size()) != run.steps)
    throw InputError((dir / "steps.csv").string() + ": " + std::to_string(steps.rows.size()) +
                     " steps, summary.json says " + std::to_string(run.steps) + " (truncated?)");

  Episode episode(config, scene, run.seed);
  episode.set_observer(true);
  if (run.calibrated) episode.calibrate();
  std::unordered_set<std::string> primitive_names;
  for (const Primitive& p : episode.planner().primitives()) primitive_names.insert(p.name);

  FolderDecisions out;
  out.decisions = Decisions(voices);
  out.source = "replay";
  out.episodes = 1;
  const std::string where = dir.string();
  for (size_t row = 0; row < steps.rows.size(); ++row) {
    const long long logged_step = steps.integer(row, c_step);
    const auto diverges = [&](const std::string& what) {
      return InputError(steps.where(row) + ": the replay diverges at step " + std::to_string(logged_step) + ": " + what);
    };
    if (logged_step != episode.steps_taken()) throw diverges("the log's steps are not in order");
    if (episode.done()) throw diverges("the replayed episode has ended (" + episode.reason() + ")");
    const std::string& policy = steps.rows[row][c_policy];
    const Command logged{steps.number(row, c_v), steps.number(row, c_w)};
    const bool routine = policy.find(':') != std::string::npos;  // "<routine>:<stage>"
    // A routine's step: the routine acts again (it must, or the replay has diverged). A
    // primitive or a command: applied with the routines held off, since none acted here.
    const StepRecord& r = routine ? episode.step_with(logged, true)
                          : primitive_names.count(policy) ? episode.step_primitive(policy, false)
                                                          : episode.step_with(logged, false);
    const double dx = r.state.x - steps.number(row, c_x), dy = r.state.y - steps.number(row, c_y);
    const double dtheta = std::remainder(r.state.theta - steps.number(row, c_theta), 2.0 * kPi);
    if (std::hypot(dx, dy) > kReplayTolerance || std::abs(dtheta) > kReplayTolerance)
      throw diverges("the pose is (" + format_double(r.state.x) + ", " + format_double(r.state.y) + ", " +
                     format_double(r.state.theta) + "), the log's (" + steps.rows[row][c_x] + ", " + steps.rows[row][c_y] +
                     ", " + steps.rows[row][c_theta] + ")");
    if (routine != r.routine || (routine && r.policy != policy))
      throw diverges("the log's policy is " + policy + ", the replay's " + r.policy);
    if (std::abs(r.command.v - logged.v) > kReplayTolerance || std::abs(r.command.omega - logged.omega) > kReplayTolerance)
      throw diverges("the command is (" + format_double(r.command.v) + ", " + format_double(r.command.omega) +
                     "), the log's (" + steps.rows[row][c_v] + ", " + steps.rows[row][c_w] + ")");
    ++out.steps;
    if (out.controller.empty() && !routine)  // who chose: the planner (it logs a commitment) or another
      out.controller = !steps.rows[row][c_commit].empty() ? "planner"
                       : primitive_names.count(policy)      ? "primitives"
                                                            : policy;
    take_choice(episode, r, voices, episode_id, where, steps.rows[row][c_commit], out);
  }
  const double path = episode.summary().path_length_m;
  if (std::abs(path - run.path_length_m) > kReplayTolerance * std::max(1.0, static_cast<double>(run.steps)))
    throw InputError((dir / "summary.json").string() + ": the replay diverges after the last step: path length " +
                     format_double(path) + " m, summary.json says " + format_double(run.path_length_m) + " m");
  return out;
}

}  // namespace aif::fit
