// Per-episode metrics and their JSON line (see include/aif/eval/metrics.hpp).
#include "aif/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "aif/error.hpp"
#include "aif/model.hpp"

namespace aif::eval {

double spl(bool success, double oracle_length, double path_length) {
  if (!success) return 0.0;
  if (!(oracle_length > 0.0)) return 1.0;
  return oracle_length / std::max(path_length, oracle_length);
}

double soft_spl(bool success, double oracle_length, double remaining_length, double path_length) {
  if (success) return spl(true, oracle_length, path_length);
  if (!(oracle_length > 0.0)) return 0.0;
  const double done = std::clamp(1.0 - remaining_length / oracle_length, 0.0, 1.0);
  return done * oracle_length / std::max(path_length, oracle_length);
}

EpisodeMetrics episode_metrics(const EpisodeSummary& s, double oracle_length_m,
                               double remaining_m) {
  EpisodeMetrics m;
  m.seed = s.seed;
  m.success = s.success;
  m.reason = s.reason();
  m.failure = to_string(s.failure);
  m.steps = s.steps;
  m.pickup_step = s.pickup_step;
  m.home_step = s.home_step;
  m.steps_to_detection = s.detection_step;
  m.path_length_m = s.path_length_m;
  m.oracle_length_m = oracle_length_m;
  // No oracle path (a jittered start the robot cannot leave): SPL is undefined, not 0.
  m.spl = oracle_length_m >= 0.0 ? spl(s.success, oracle_length_m, s.path_length_m)
                                 : std::numeric_limits<double>::quiet_NaN();
  m.soft_spl = oracle_length_m >= 0.0 && remaining_m >= 0.0
                   ? soft_spl(s.success, oracle_length_m, remaining_m, s.path_length_m)
                   : std::numeric_limits<double>::quiet_NaN();
  m.blocked_steps = s.blocked_steps;
  m.escapes = s.escapes;
  m.grasp_attempts = s.grasp_attempts;
  m.model_error = params_distance(s.model_final, s.plant);
  m.map_precision = s.map.precision;
  m.map_recall = s.map.recall;
  // Rounded here, not when written: the line read back (--resume, aif report) is then the
  // episode as it ran.
  m.object_entropy.reserve(s.object_entropy.size());
  for (const double h : s.object_entropy) m.object_entropy.push_back(std::round(h * 1000.0) / 1000.0);
  return m;
}

nlohmann::ordered_json metrics_to_json(const EpisodeMetrics& m) {
  nlohmann::ordered_json j;
  j["index"] = m.index;
  j["family"] = m.family;
  j["scene"] = m.scene;
  j["scene_seed"] = m.scene_seed;
  j["seed"] = m.seed;
  j["clutter"] = m.clutter;
  j["success"] = m.success;
  j["reason"] = m.reason;
  if (m.failure.empty()) j["failure"] = nullptr;
  else j["failure"] = m.failure;
  j["steps"] = m.steps;
  j["pickup_step"] = m.pickup_step;
  j["home_step"] = m.home_step;
  if (m.steps_to_detection >= 0) j["steps_to_detection"] = m.steps_to_detection;
  else j["steps_to_detection"] = nullptr;
  j["path_length_m"] = m.path_length_m;
  j["oracle_length_m"] = m.oracle_length_m;
  if (std::isfinite(m.spl)) j["spl"] = m.spl;
  else j["spl"] = nullptr;
  if (std::isfinite(m.soft_spl)) j["soft_spl"] = m.soft_spl;
  else j["soft_spl"] = nullptr;
  j["blocked_steps"] = m.blocked_steps;
  j["escapes"] = m.escapes;
  j["grasp_attempts"] = m.grasp_attempts;
  j["model_error"] = m.model_error;
  j["map_precision"] = m.map_precision;
  j["map_recall"] = m.map_recall;
  if (!m.object_entropy.empty()) j["object_entropy_bits"] = m.object_entropy;
  j["wall_time_s"] = m.wall_time_s;
  return j;
}

namespace {

const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected a JSON object per line");
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(where + ": " + key + ": missing");
  return *it;
}

double number(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = field(j, key, where);
  if (!v.is_number()) throw InputError(where + ": " + key + ": expected a number");
  return v.get<double>();
}

int integer(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = field(j, key, where);
  if (!v.is_number_integer()) throw InputError(where + ": " + key + ": expected an integer");
  return v.get<int>();
}

uint64_t unsigned_integer(const nlohmann::json& j, const char* key, const std::string& where) {
  const auto& v = field(j, key, where);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<int64_t>() >= 0))
    throw InputError(where + ": " + key + ": expected a non-negative integer");
  return v.get<uint64_t>();
}

}  // namespace

EpisodeMetrics metrics_from_json(const nlohmann::json& j, const std::string& where) {
  EpisodeMetrics m;
  m.index = integer(j, "index", where);
  if (m.index < 0) throw InputError(where + ": index: expected a non-negative integer");
  if (const auto it = j.find("family"); it != j.end()) {
    if (!it->is_string()) throw InputError(where + ": family: expected a string");
    m.family = it->get<std::string>();
  }
  const auto& scene = field(j, "scene", where);
  if (!scene.is_string()) throw InputError(where + ": scene: expected a string");
  m.scene = scene.get<std::string>();
  m.scene_seed = unsigned_integer(j, "scene_seed", where);
  m.seed = unsigned_integer(j, "seed", where);
  m.clutter = number(j, "clutter", where);
  const auto& success = field(j, "success", where);
  if (!success.is_boolean()) throw InputError(where + ": success: expected true or false");
  m.success = success.get<bool>();
  const auto& reason = field(j, "reason", where);
  if (!reason.is_string()) throw InputError(where + ": reason: expected a string");
  m.reason = reason.get<std::string>();
  const auto& failure = field(j, "failure", where);
  if (!failure.is_null() && !failure.is_string())
    throw InputError(where + ": failure: expected a string or null");
  m.failure = failure.is_null() ? "" : failure.get<std::string>();
  m.steps = integer(j, "steps", where);
  m.pickup_step = integer(j, "pickup_step", where);
  m.home_step = integer(j, "home_step", where);
  // Missing in lines from before the object search: as null.
  if (const auto it = j.find("steps_to_detection"); it != j.end() && !it->is_null())
    m.steps_to_detection = integer(j, "steps_to_detection", where);
  m.path_length_m = number(j, "path_length_m", where);
  m.oracle_length_m = number(j, "oracle_length_m", where);
  m.spl = field(j, "spl", where).is_null() ? std::numeric_limits<double>::quiet_NaN()
                                            : number(j, "spl", where);
  m.soft_spl = field(j, "soft_spl", where).is_null() ? std::numeric_limits<double>::quiet_NaN()
                                                      : number(j, "soft_spl", where);
  m.blocked_steps = integer(j, "blocked_steps", where);
  m.escapes = integer(j, "escapes", where);
  m.grasp_attempts = integer(j, "grasp_attempts", where);
  m.model_error = number(j, "model_error", where);
  m.map_precision = number(j, "map_precision", where);
  m.map_recall = number(j, "map_recall", where);
  if (const auto it = j.find("object_entropy_bits"); it != j.end()) {
    if (!it->is_array()) throw InputError(where + ": object_entropy_bits: expected a list of numbers");
    for (const auto& h : *it) {
      if (!h.is_number()) throw InputError(where + ": object_entropy_bits: expected a list of numbers");
      m.object_entropy.push_back(h.get<double>());
    }
  }
  m.wall_time_s = number(j, "wall_time_s", where);
  return m;
}

}  // namespace aif::eval
