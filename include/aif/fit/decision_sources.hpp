// Where a fit's decisions come from:
//  - the folders of `aif run --log-candidates`: candidates.csv holds every candidate's raw voice
//    scores at each planned step, steps.csv each step's policy and commitment;
//  - any other run folder (aif run, Python's Episode.write_outputs, `aif view --drive`): the
//    episode is replayed from its config.yaml, scene.yaml and summary.json's seed, each logged
//    choice applied in turn, and the planner, as an observer, scores the nine candidates under
//    the agent's own belief and model at every step (the replay must reproduce the logged
//    poses to 1e-9 m);
//  - the folders of `aif eval`: each episode is run again from its scene, seed and config, and
//    its decisions are taken from the planner (a baseline's under the planner as an observer),
//    so no log of the scores is needed.
//
// Of the active-inference planner's own steps, only fresh decisions are fitted: planned steps
// whose commitment is `new`, where the agent chose among all candidates with no commitment in
// force. A `kept` step repeats an earlier choice (counting it again would weigh that one draw
// several times), and a `better` or `unsafe` switch is made by the commitment's margin rule,
// not by the policy posterior alone (fitting it as a free choice would bias the weights). Any
// other controller's step is a decision: a primitive chosen (the random baseline, a Python
// controller, a person at the keys), or a continuous command (the reactive, frontier and
// coverage baselines, Episode.step_with) assigned to the nearest primitive, with the
// assignment's error reported. Steps a routine takes (a policy "<routine>:<stage>") are never
// decisions.
#pragma once

#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/episode.hpp"
#include "aif/fit/decisions.hpp"

namespace aif::fit {

// The config a run or eval folder ran with (its config.yaml). InputError "<folder>: ..." when the
// folder is neither, holds no config.yaml, or (a run folder) neither candidates.csv nor the
// scene.yaml a replay needs.
Config folder_config(const std::string& folder);

// The config keys that define the voices: planner.voices and every voices.* key.
std::vector<std::string> voice_definition_keys();
// The first of those keys whose values differ ("" when they all agree).
std::string differing_voice_key(const Config& a, const Config& b);

// The voices a config's planner sums: planner.voices without the disabled ones, in order.
std::vector<std::string> enabled_voices(const Config& config);
// A voice's configured weight (voices.<name>.weight).
double configured_weight(const Config& config, const std::string& voice);

// The fresh decisions of the step just taken (nothing when it is not one), over `voices`.
// InputError "<where>: step S: voice V scored <x> ..." on a score that is not finite.
void add_fresh_decision(const Episode& episode, const StepRecord& record, const std::vector<std::string>& voices,
                        int episode_id, const std::string& where, Decisions& out);

// How the choices of a controller other than the planner were matched to its candidates. A
// command's distance to a primitive is measured in units of the plant's clip
// (|dv| / plant.v_cmd_max, |domega| / plant.omega_cmd_max), and the nearest one is the choice.
struct ChoiceAssignment {
  long long primitives = 0;  // choices that were one of the primitives
  long long nearest = 0;     // continuous commands assigned to the nearest primitive
  // Over the `nearest` choices: the command's difference from its primitive (command units).
  double mean_v_error = 0.0, max_v_error = 0.0;
  double mean_omega_error = 0.0, max_omega_error = 0.0;

  void add_exact() { ++primitives; }
  void add_nearest(double v_error, double omega_error);
  void append(const ChoiceAssignment& other);
};

// What one folder gave.
struct FolderDecisions {
  Decisions decisions;
  int episodes = 0;
  // "candidates" (candidates.csv), "replay" (a run folder's logged choices) or "rerun" (an
  // eval folder's episodes).
  std::string source;
  std::string controller;   // who chose: "planner", or the controller's name
  long long steps = 0;          // the steps of the folder's episodes (replay and rerun)
  long long routine_steps = 0;  // of those, the steps a routine took (never decisions)
  ChoiceAssignment assignment;
};

// Every decision in a run or eval folder, over `voices` (each must be one the planner
// summed), episodes numbered from `first_episode`. InputError "<file>: ..." on a folder with
// neither candidates nor what a replay needs, a truncated or malformed CSV, a score that is
// NaN or infinite, a replay that diverges from the log (naming the step).
FolderDecisions folder_decisions(const std::string& folder, const Config& config,
                                 const std::vector<std::string>& voices, int first_episode);

}  // namespace aif::fit
