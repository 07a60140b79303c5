// A run folder's logged choices made again under the planner as an observer: the episode is
// rebuilt from config.yaml, scene.yaml and summary.json's seed (calibrated when it was), each
// row of steps.csv applied in turn (a primitive by name, a routine's step by letting the
// routine act, any other command as it was logged), and the planner scores the candidates of
// every step no routine takes. Every step's pose must be the logged one to 1e-9 m (and rad);
// the first that is not is named, and nothing is fitted.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/fit/decision_sources.hpp"

namespace aif::fit {

// The largest difference of a replayed pose from the logged one that is still the same run.
inline constexpr double kReplayTolerance = 1e-9;

// Whether `dir` holds what a replay needs (steps.csv, scene.yaml, summary.json).
bool replayable(const std::filesystem::path& dir);

// The decisions of the run in `dir` (config: its config.yaml), numbered `episode_id`.
// InputError "<dir>/steps.csv:<line>: the replay diverges at step S: ..." on a divergence;
// "<file>: ..." on a missing, truncated or malformed file.
FolderDecisions replay_run_folder(const std::filesystem::path& dir, const Config& config,
                                  const std::vector<std::string>& voices, int episode_id);

}  // namespace aif::fit
