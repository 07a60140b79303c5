// The reactive baseline: no map and no learned model. Among the ray directions it picks the
// one that best combines goal attraction (cos of its angle to the goal bearing) with room
// (its free range), skipping rays shorter than a minimum clearance, and steers toward it;
// speed falls as the way straight ahead shrinks. A vector-field-histogram-style rule on the
// same rays and plant as the paper's agent.
#pragma once

#include <span>

#include "aif/config.hpp"
#include "aif/observation.hpp"
#include "aif/plant.hpp"

namespace aif {

Command reactive_command(const ControllerConfig& cfg, const SensingConfig& sensing,
                         const RayFan& fan, const Observation& obs);

}  // namespace aif
