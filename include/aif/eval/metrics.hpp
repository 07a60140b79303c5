// Per-episode evaluation metrics: what one line of episodes.jsonl holds. Success, reason and the
// counters come from the EpisodeSummary; the oracle's round-trip length (include/aif/oracle.hpp)
// turns path length into SPL (Anderson et al. 2018).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/episode.hpp"

namespace aif::eval {

// Success weighted by (normalised inverse) path length: success x oracle / max(path, oracle).
// An oracle length of 0 (home on the object) gives 1 for a success; a failure gives 0.
double spl(bool success, double oracle_length, double path_length);

// Soft-SPL (Datta et al. 2021): like SPL, with success replaced by the fraction of the task's
// oracle length done, 1 - remaining / oracle (clipped to [0, 1]); equal to SPL on a success.
double soft_spl(bool success, double oracle_length, double remaining_length, double path_length);

struct EpisodeMetrics {
  int index = 0;              // episode number in the run (0-based); fixes scene and seed
  std::string family;         // the room family (a suite's, random_scene.family), "default" or "files"
  std::string scene;          // "default", "random" or the scene file's name (in a suite: its path)
  uint64_t scene_seed = 0;    // the room's seed (random scenes, suites; `aif scene random --seed`)
  uint64_t seed = 0;          // the episode's seed (`aif run --seed`)
  double clutter = 0.0;       // floor fraction covered by furniture (-)
  bool success = false;
  std::string reason;         // success | step_cap
  std::string failure;        // "" on success, else a FailureClass name (JSON null on success)
  int steps = 0;
  int pickup_step = -1;       // -1: never picked up
  int home_step = -1;
  // The steps.csv row of the first detection of the object (task.object_known false); -1 (JSON
  // null) when the place was given or the object never seen.
  int steps_to_detection = -1;
  double path_length_m = 0.0;
  double oracle_length_m = 0.0;  // shortest home -> object -> home for the robot (m); -1: none
  double spl = 0.0;              // NaN (JSON null) when there is no oracle path
  double soft_spl = 0.0;         // NaN (JSON null) when there is no oracle path
  int blocked_steps = 0;
  int escapes = 0;
  int grasp_attempts = 0;
  double model_error = 0.0;   // final learned model vs the plant (Euclidean, 5 parameters)
  double map_precision = 0.0;
  double map_recall = 0.0;
  // With task.object_known false: the object belief's entropy (bits, rounded to 0.001) every
  // kObjectEntropyEvery steps and after the last (EpisodeSummary::object_entropy); empty, and
  // no key in the JSON line, when the place was given.
  std::vector<double> object_entropy;
  double wall_time_s = 0.0;   // the only field that differs between identical runs
};

// Fills everything but index, family, scene, scene_seed, clutter and wall_time_s. oracle_length_m < 0
// (no oracle path: a jittered start the robot cannot leave) leaves SPL undefined (NaN).
// `remaining_m` is the oracle's length of what was left of the task at the end (to the object
// and back home, or home with the object; 0 on a success), for soft-SPL.
EpisodeMetrics episode_metrics(const EpisodeSummary& summary, double oracle_length_m,
                               double remaining_m = 0.0);

// One JSON object, keys in the order above (wall_time_s last); object_entropy as
// "object_entropy_bits", only when there is one.
nlohmann::ordered_json metrics_to_json(const EpisodeMetrics& m);
// Throws InputError naming `where` (e.g. "out/episodes.jsonl:12") on a missing or bad key
// (`family` may be missing, in lines from before families: "").
EpisodeMetrics metrics_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace aif::eval
