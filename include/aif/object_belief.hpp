// The belief over the object's place in the object search (task.object_known: false,
// docs/object-search.md; ours). A probability grid on the belief map's grid, P(k) = P(the
// object's centre lies in cell k), summing to 1:
//   prior          P0: uniform over the grid's cells (the robot knows nothing of the room), or
//                  the scene's object_prior (scene.hpp);
//   prediction     P(k) <- (1 - m) P(k) + m P0(k) each step (m = task.search.move_probability):
//                  the object may have been moved (the robot pushes it reaching for it), and a
//                  place ruled out wrongly (a look the scan misjudged) is never ruled out for
//                  good (unless its prior is 0);
//   visible region V_t: cells whose centre lies, with a margin of half a cell's diagonal, within
//                  the detection range and field of view and nearer than both range rays of
//                  this step's scan that bound its bearings, less the object's half size (what
//                  the scan saw ends behind the cell: the robot's own evidence of a clear line
//                  of sight), and the cells under the robot's body (it would push the object);
//   no detection   P(k) <- P(k) x beta for k in V_t (beta = miss_probability), renormalised;
//   detection at z P(k) <- P(k) x [(1 - beta) g(z - c_k) + alpha / A(V_t)], renormalised, with
//                  g a 2-D Gaussian of sd sqrt(sigma^2 + cell^2 / 12) (the position noise and
//                  the cell's extent), alpha = false_probability, A(V_t) the visible area;
//   entropy        H = -sum P(k) log2 P(k) (bits; log2 of the cell count for the uniform prior).
// Beside the grid, the estimate of the object's position (the mean of the last detections near
// it), which is the goal once the object has been seen, and the search goal while there is none:
// the reachable cell with the most belief mass per metre.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "aif/config.hpp"
#include "aif/grid.hpp"
#include "aif/math.hpp"
#include "aif/object_detection.hpp"
#include "aif/observation.hpp"
#include "aif/scene.hpp"

namespace aif {

struct ObjectBelief {
  GridGeometry grid;
  std::vector<double> probability;  // P(k), sums to 1
  std::vector<double> prior;        // P0(k), the scene's prior; empty: uniform (1 / N)
  std::vector<int> visible;         // V_t of the last update (cell indices)
  double entropy_bits = 0.0;        // H of probability
  // The object's estimated position, from detections: the goal while `tracking`.
  bool tracking = false;
  Vec2 estimate;
  int estimate_count = 0;           // detections averaged into it (capped)
  int missed_looks = 0;             // steps in a row with its place in view and no detection
};

// The belief at its prior: the scene's `prior` over `grid` when given, else uniform.
ObjectBelief make_object_belief(const GridGeometry& grid, const ObjectPrior* prior = nullptr);

// The scene's prior over `grid`: each cell weighs prior.background plus the weights of the
// regions that hold its centre, normalised to sum 1. Empty when the weights sum to 0 (no cell
// of this grid has any weight).
std::vector<double> prior_probability(const GridGeometry& grid, const ObjectPrior& prior);

// -sum p log2 p over the cells (0 log 0 = 0), in bits.
double entropy_bits(std::span<const double> probability);

// V_t (see above) from `pose`: the scan's fan and ranges, written into `out` in row-major order.
// `slack` (the object's half size): no object centre lies closer than this to what a ray hit,
// so a cell may reach that far past the ray's end (the cells against a wall can be seen).
// Cells wholly within `body_radius` of the robot centre count as seen too: the body would push
// the object away.
void visible_cells(const GridGeometry& grid, const DetectionConfig& cfg, const Pose2& pose,
                   const RayFan& fan, std::span<const double> ranges, double slack,
                   double body_radius, std::vector<int>& out);

// The prediction step: P <- (1 - move_probability) P + move_probability P0 (P0 = 1 / N when
// uniform): a moved object lands where the prior says objects are.
void predict_object_belief(ObjectBelief& b, double move_probability);

// Bayes' rule for a step without a detection: the cells of `visible` times `miss`, the whole
// renormalised. A belief that would sum to 0 (beta = 0 and every possible cell seen) starts
// again from the prior.
void update_without_detection(ObjectBelief& b, std::span<const int> visible, double miss);

// Bayes' rule for a detection at `z` with `visible_count` cells in view (see above).
void update_with_detection(ObjectBelief& b, Vec2 z, size_t visible_count,
                           const DetectionConfig& cfg);

// The estimate follows the detections: without one, a detection starts it; a detection within
// `gate` of it refines it (the mean of the last few, so it follows an object the robot pushes).
// It is dropped after `drop_after` steps in a row in which its cell was in `visible` and no
// detection came within the gate (a false detection, or an object moved away).
void update_estimate(ObjectBelief& b, const ObjectDetection& d, std::span<const int> visible,
                     const DetectionConfig& cfg);

// The expected information gain about the object's place (bits) of one look at a region V that
// holds `visible_mass` = sum of P(k) over V: the mutual information between the place and the
// binary report (detected / not), with P(report | k in V) = (1 - miss) + miss x false_probability
// and P(report | k not in V) = false_probability:
//   IG = h(P(report)) - [p_V h((1 - miss) + miss alpha) + (1 - p_V) h(alpha)],
// h the binary entropy in bits. It equals H(b) - E_report[H(b | report)] exactly for that model
// (the posteriors of update_without_detection, and after a report b restricted to V and
// renormalised when alpha = 0: the report's position is not used). The object search's term of
// the epistemic voice (docs/object-search.md).
double expected_information_gain(double visible_mass, double miss, double false_probability);

// The search goal: among cells with a finite cost-to-go D(k) from the robot, the one that
// maximises M(k) / (D(k) + look_cost), M(k) the belief mass in the (2w+1)^2 cells around k: the
// classic index rule of search theory (look next where the chance of finding per unit cost is
// largest). Without any reachable cell, the same with the straight-line distance from `robot`.
// Ties go to the first cell in row-major order. With `previous` (the last step's search goal)
// and cfg.goal_hysteresis h > 0, the previous goal's cell stays the goal while it counts and its
// score is at least (1 - h) x the best: the search does not flip between two goals of nearly
// equal score, driving to neither.
Vec2 choose_search_goal(const ObjectBelief& b, std::span<const double> cost_to_go, Vec2 robot,
                        const SearchConfig& cfg, std::optional<Vec2> previous = std::nullopt);

}  // namespace aif
