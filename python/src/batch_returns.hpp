// What aif.vector.CollectReturnVectorEnv's reset() and step() return besides the observation
// views, built in C++ from the batch's buffers in one call: fresh NumPy arrays (Gymnasium's
// vector envs return new reward, flag and info arrays each step), so Python does not loop over
// the fields or over the slots whose episodes ended.
#pragma once

#include <cstddef>

#include "aif/batch/episode_batch.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

// summary.json's dict of the episode that ended in slot i in the last step, without the
// wall-clock fields (the batch does not time its episodes). IndexError if none ended there.
py::object ended_summary(const EpisodeBatch& b, size_t i);
// EpisodeBatch::finished() as a list of dicts: slot, seed, steps, routine_steps,
// episode_return, and summary (summary.json's dict, as ended_summary).
py::list finished_episodes(const EpisodeBatch& b);

// The per-step infos: seed, steps, routine_steps, routine, blocked, phase, primitive (fresh
// copies of the last step's buffers), each followed by its "_key" mask (all true, one array
// for every key).
py::dict batch_infos(const EpisodeBatch& b);

// (rewards, terminated, truncated, infos) after a step: fresh arrays, and the infos of
// batch_infos plus, where episodes ended, what the class docstring of aif.vector describes
// (final_obs, final_info with same-step autoreset; reason, success, summary, episode
// otherwise).
py::tuple batch_step_returns(const EpisodeBatch& b);

}  // namespace aif::py_bindings
