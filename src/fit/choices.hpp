// The decision a fit takes from one step, by the rule decision_sources.hpp states: the
// planner's fresh decision, or another controller's choice that the planner scored as an
// observer (a continuous command assigned to the nearest primitive).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "aif/episode.hpp"
#include "aif/fit/decision_sources.hpp"
#include "aif/primitives.hpp"

namespace aif::fit {

struct NearestPrimitive {
  size_t index = 0;
  double v_error = 0.0, omega_error = 0.0;  // |command - primitive|, per component
};

// The primitive nearest to `u` in units of the plant's clip (|dv| / v_scale, |domega| /
// omega_scale); of equally near ones the first.
NearestPrimitive nearest_primitive(const std::vector<Primitive>& primitives, Command u, double v_scale,
                                   double omega_scale);

// The step just taken as a decision into out.decisions, if it is one; a routine's step is
// counted in out.routine_steps. `logged_commitment` is what steps.csv says of a replayed
// step's commitment ("" for none): a step the planner made and replayed as an outside choice
// is fitted only when it was "new". InputError "<where>: step S: voice V scored ..." on a
// score that is not finite.
void take_choice(const Episode& episode, const StepRecord& record, const std::vector<std::string>& voices,
                 int episode_id, const std::string& where, std::string_view logged_commitment, FolderDecisions& out);

}  // namespace aif::fit
