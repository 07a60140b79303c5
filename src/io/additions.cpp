#include "io/additions.hpp"

namespace aif {

const std::vector<Addition>& additions() {
  static const std::vector<Addition> list = {
      {"plant.collision", "ray",
       "motion check by a Bullet convex sweep of the footprint, not the centre ray of sec 4.2"},
      {"voices.safety.blocked_penalty", "0",
       "a refused step is a tactile cue: candidates driving the same way again are penalised"},
      {"escape.blocked_is_contact", "false",
       "a refused step counts as contact for the escape trigger (traps behind the ray fan)"},
      {"voices.goal.distance", "euclidean",
       "the goal voice measures cost-to-go over the belief map and heads along its descent"},
      {"voices.safety.unseen_penalty", "0",
       "candidates moving into never-observed cells (behind the ray fan) carry that risk"},
      {"map.cell_size", "0", "the map keeps the paper's cell size in rooms of any size"},
      {"map.contact_evidence", "false",
       "a refused step marks the obstacle it met in the map (tactile evidence)"},
  };
  return list;
}

}  // namespace aif
