// Where a fit's decisions come from: the folders of `aif run --log-candidates` (candidates.csv
// holds every candidate's raw voice scores at each planned step, steps.csv each step's policy and
// commitment, config.yaml the voices' definitions) and of `aif eval` (config.yaml, run.json and
// episodes.jsonl: each episode is run again from its scene, seed and config, and its decisions
// taken from the planner, so no log of the scores is needed).
//
// Only fresh decisions are fitted: planned steps whose commitment is `new`, where the agent
// chose among all candidates with no commitment in force. A `kept` step repeats an earlier
// choice (counting it again would weigh that one draw several times), and a `better` or `unsafe`
// switch is made by the commitment's margin rule, not by the policy posterior alone (fitting it
// as a free choice would bias the weights). Steps a routine takes (a policy "<routine>:<stage>")
// are never decisions.
#pragma once

#include <string>
#include <vector>

#include "aif/config.hpp"
#include "aif/episode.hpp"
#include "aif/fit/decisions.hpp"

namespace aif::fit {

// The config a run or eval folder ran with (its config.yaml). InputError "<folder>: ..." when the
// folder is neither, or holds no config.yaml.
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

// Every fresh decision in a run or eval folder, over `voices` (each must be one the planner
// summed), episodes numbered from `first_episode`. InputError "<file>: ..." on a folder without
// candidates, a truncated or malformed CSV, a score that is NaN or infinite.
Decisions folder_decisions(const std::string& folder, const Config& config, const std::vector<std::string>& voices,
                           int first_episode, int* episodes_read = nullptr);

}  // namespace aif::fit
