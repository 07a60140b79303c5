// The returns of aif.vector.CollectReturnVectorEnv (batch_returns.hpp). They were built in
// Python, some twenty NumPy calls a step plus a loop over the ended slots; one C++ call makes
// the same arrays, the same keys in the same order, the same dtypes.
#include "batch_returns.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aif/outputs.hpp"

namespace aif::py_bindings {

namespace {

// v where the slot's episode ended, 0 elsewhere (np.where(mask, v, 0)).
template <class T>
py::array where_ended(const std::vector<T>& v, const std::vector<uint8_t>& ended,
                      py::dtype dtype = py::dtype::of<T>()) {
  std::vector<T> w(v.size(), T{});
  for (size_t i = 0; i < v.size(); ++i)
    if (ended[i]) w[i] = v[i];
  return fresh(w, dtype);
}

// The per-step info keys in aif.vector's order (its _INFO_KEYS), of a BatchStep or of a
// BatchEnded (which carries the same fields for the ended episodes): f(key, buffer, dtype).
template <class Fields, class F>
void for_each_info(const Fields& s, F&& f) {
  f("seed", s.seed, py::dtype::of<uint64_t>());
  f("steps", s.steps, py::dtype::of<int32_t>());
  f("routine_steps", s.routine_steps, py::dtype::of<int32_t>());
  f("routine", s.routine, numpy_bool());
  f("blocked", s.blocked, numpy_bool());
  f("phase", s.phase, py::dtype::of<int8_t>());
  f("primitive", s.primitive, py::dtype::of<int32_t>());
}

py::str mask_key(const char* key) { return py::str("_" + std::string(key)); }

py::object objects(size_t n) {  // np.full(n, None, dtype=object)
  using namespace pybind11::literals;
  return py::module_::import("numpy").attr("full")(n, py::none(), "dtype"_a = "object");
}

// Row i of an observation buffer of `cols` columns, as a new (cols,) array.
template <class T>
py::array fresh_row(const std::vector<T>& v, size_t i, size_t cols) {
  return fresh(v.data() + i * cols, cols);
}

// The ended episode's last observation in slot i: aif.gym's observation dict (no pose).
py::dict ended_observation(const BatchObservation& o, size_t i, size_t rays) {
  py::dict d;
  d["goal_bearing"] = fresh_row(o.goal_bearing, i, 1);
  d["goal_distance"] = fresh_row(o.goal_distance, i, 1);
  d["has_object"] = fresh_row(o.has_object, i, 1);
  d["rays"] = fresh_row(o.rays, i, rays);
  d["velocities"] = fresh_row(o.velocities, i, 2);
  return d;
}

// The episodes that ended in the last step, into `infos` (CollectReturnVectorEnv's docstring).
void add_ended(const EpisodeBatch& b, py::dict& infos) {
  const BatchEnded& e = b.ended();
  const size_t n = b.size();
  const py::array mask = fresh(e.ended, numpy_bool());  // ended is 0 or 1
  py::dict info;
  for_each_info(e, [&](const char* key, const auto& v, py::dtype dtype) {
    info[key] = where_ended(v, e.ended, dtype);
    info[mask_key(key)] = mask;
  });
  py::object reason = objects(n), summary = objects(n);
  std::vector<uint8_t> success(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (!e.ended[i]) continue;
    const py::object s = ended_summary(b, i);
    summary.attr("__setitem__")(i, s);
    reason.attr("__setitem__")(i, s["reason"]);
    success[i] = s["success"].cast<bool>() ? 1 : 0;
  }
  info["reason"] = reason;
  info["_reason"] = mask;
  info["success"] = fresh(success, numpy_bool());
  info["_success"] = mask;
  info["summary"] = summary;
  info["_summary"] = mask;
  // The return as its own key: "episode" ({"r", "l", "t"}) is Gymnasium's
  // RecordEpisodeStatistics', which refuses an env that fills it already.
  info["episode_return"] = where_ended(e.episode_return, e.ended);
  info["_episode_return"] = mask;

  if (b.options().auto_reset == AutoReset::kSameStep) {
    py::object final_obs = objects(n);
    for (size_t i = 0; i < n; ++i)
      if (e.ended[i]) final_obs.attr("__setitem__")(i, ended_observation(e.observation, i, b.ray_count()));
    infos["final_obs"] = final_obs;
    infos["_final_obs"] = mask;
    infos["final_observation"] = final_obs;  // gymnasium 0.29's name
    infos["_final_observation"] = mask;
    infos["final_info"] = info;
    infos["_final_info"] = mask;
  } else {
    // The ended step is the returned one: its keys are the step's own already.
    for (const char* key : {"reason", "_reason", "success", "_success", "summary", "_summary",
                            "episode_return", "_episode_return"})
      infos[key] = info[key];
  }
}

}  // namespace

namespace {
// summary.json's dict without the wall-clock fields: the batch does not time its episodes.
py::object untimed_summary(const EpisodeSummary& s) {
  nlohmann::ordered_json j = summary_to_json(s, 0.0);
  j.erase("wall_time_s");
  j.erase("steps_per_second");
  return json_to_python(j);
}
}  // namespace

py::object ended_summary(const EpisodeBatch& b, size_t i) {
  if (i >= b.size() || !b.ended().ended[i])
    throw py::index_error("EpisodeBatch.ended_summary: slot " + std::to_string(i) +
                          " did not end in the last step");
  return untimed_summary(b.ended().summary[i]);
}

py::list finished_episodes(const EpisodeBatch& b) {
  py::list out;
  for (const FinishedEpisode& f : b.finished()) {
    py::dict d;
    d["slot"] = f.slot;
    d["seed"] = f.seed;
    d["steps"] = f.steps;
    d["routine_steps"] = f.routine_steps;
    d["episode_return"] = f.episode_return;
    d["summary"] = untimed_summary(f.summary);
    out.append(d);
  }
  return out;
}

py::dict batch_infos(const EpisodeBatch& b) {
  std::vector<uint8_t> all(b.size(), 1);
  const py::array everywhere = fresh(all, numpy_bool());
  py::dict infos;
  for_each_info(b.last_step(), [&](const char* key, const auto& v, py::dtype dtype) {
    infos[key] = fresh(v, dtype);
    infos[mask_key(key)] = everywhere;
  });
  return infos;
}

py::tuple batch_step_returns(const EpisodeBatch& b) {
  const BatchStep& s = b.last_step();
  py::dict infos = batch_infos(b);
  const std::vector<uint8_t>& ended = b.ended().ended;
  if (std::any_of(ended.begin(), ended.end(), [](uint8_t x) { return x != 0; })) add_ended(b, infos);
  return py::make_tuple(fresh(s.reward), fresh(s.terminated, numpy_bool()),
                        fresh(s.truncated, numpy_bool()), infos);
}

}  // namespace aif::py_bindings
