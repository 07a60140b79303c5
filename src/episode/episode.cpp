// The loop of sec 14 over the stages of stages.hpp, the error policy of a step, and the record
// of each step, filled in one place.
#include "aif/episode.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "aif/error.hpp"
#include "aif/primitives.hpp"
#include "stages.hpp"

namespace aif {

namespace {

GridGeometry grid_for(const Config& cfg, const Scene& scene) {
  return belief_grid(cfg.map, scene.width, scene.height);
}

EpisodeSetup make_setup(const Config& config, const Scene& scene, uint64_t seed) {
  EpisodeSetup m;
  m.config = config;
  m.scene = scene;
  m.seed = seed;
  m.start = draw_episode_start(config, scene, seed);
  m.ray_fan = make_ray_fan(config.sensing);
  m.true_map = true_occupancy(scene, grid_for(config, scene));
  return m;
}

EpisodeState make_state(const EpisodeSetup& m) {
  const Config& cfg = m.config;
  const uint64_t seed = m.seed;
  EpisodeState s{
      .plant = PlanarState{m.start.home.x, m.start.home.y, m.start.heading, 0.0, 0.0},
      .plant_params = cfg.plant.params,
      .belief = make_belief(grid_for(cfg, m.scene), cfg.map),
      .observation = {},
      .model = cfg.model.initial,
      .commitment = {},
      .progress = {},
      .escape = {},
      .grasp = make_grasp_routine(cfg.grasp),
      .post_pickup = {},
      .task = {},
      .summary = {},
      .trace = {},
      .field = {},   // set below for the navigator's goal voice
      .search = {},  // set below for the object search
      .profile = nullptr,
      .decision_rng = Rng(seed ^ 0x6A09E667F3BCC909ull),
      .fault_rng = Rng(seed ^ 0xBB67AE8584CAA73Bull),
      .detection_rng = Rng(seed ^ 0x3C6EF372FE94F82Bull),
      .selection_rng = Rng(seed ^ 0xA54FF53A5F1D36F1ull),
  };
  s.observation.ranges.assign(m.ray_fan.angles.size(), cfg.sensing.range);
  if (cfg.voices.goal.distance == GoalDistance::kField) {
    const NavigationConfig& nav = cfg.navigation;
    s.belief.journal_enabled = true;  // the field follows the map's changes
    s.field.emplace(s.belief.grid, DistanceFieldParams{nav.lethal, nav.inflation,
                                                                 nav.inflation_cost, nav.unknown_cost,
                                                                 nav.goal_reach});
  }
  if (!cfg.task.object_known) {
    const NavigationConfig& nav = cfg.navigation;
    s.search.emplace(ObjectSearch{
        .belief = make_object_belief(s.belief.grid, m.scene.object_prior ? &*m.scene.object_prior : nullptr),
        .detection = {},
        .reach = DistanceField(s.belief.grid, DistanceFieldParams{nav.lethal, nav.inflation,
                                                                  nav.inflation_cost,
                                                                  nav.unknown_cost, nav.goal_reach}),
        .goal = {s.plant.x, s.plant.y},
        .sweep = {},
    });
  }
  EpisodeSummary& sum = s.summary;
  sum.seed = seed;
  sum.home = m.start.home;
  sum.object_start = m.start.object;
  sum.start_heading = m.start.heading;
  sum.plant = sum.plant_final = cfg.plant.params;
  sum.model_initial = sum.model_calibrated = s.model;
  return s;
}

}  // namespace

EpisodeStart draw_episode_start(const Config& cfg, const Scene& scene, uint64_t seed) {
  Rng rng(seed);
  EpisodeStart s;
  s.heading = rng.uniform(-kPi, kPi);
  const double j = cfg.task.jitter;
  auto jittered = [&](std::array<double, 2> nominal, double clearance) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Vec2 p{nominal[0] + rng.uniform(-j, j), nominal[1] + rng.uniform(-j, j)};
      if (position_clear(scene, {p.x, p.y}, clearance)) return p;
    }
    return Vec2{nominal[0], nominal[1]};  // validated by validate_scene
  };
  s.home = jittered(scene.home, cfg.robot.radius);
  s.object = jittered(scene.object, 0.5 * cfg.object.size);
  return s;
}

Episode::Episode(const Config& config, const Scene& scene, uint64_t seed)
    : setup_(make_setup(config, scene, seed)),
      world_(setup_.scene, setup_.config, setup_.start.object),
      planner_(setup_.config, make_primitives(setup_.config.primitives)),
      state_(std::make_unique<EpisodeState>(make_state(setup_))) {
  world_.set_robot(state_->plant.pose(), state_->grasp.arm_extension, state_->grasp.finger_gap);
}

Episode::~Episode() = default;

Vec2 Episode::goal() const { return stages::current_goal(setup_, *state_, world_); }
bool Episode::done() const { return state_->task.done; }
void Episode::set_profile(StepProfile* profile) {
  state_->profile = profile;
  planner_.set_profile(profile);
}
bool Episode::success() const { return state_->summary.success; }
const PlanarState& Episode::plant_state() const { return state_->plant; }
const Belief& Episode::belief() const { return state_->belief; }
const Observation& Episode::observation() const { return state_->observation; }
const MotionParams& Episode::model() const { return state_->model; }
const GraspRoutine& Episode::grasp() const { return state_->grasp; }
const EscapeRoutine& Episode::escape() const { return state_->escape; }
const CommitmentState& Episode::commitment() const { return state_->commitment; }
const PostPickupRoutine& Episode::post_pickup() const { return state_->post_pickup; }
const MotionParams& Episode::plant_params() const { return state_->plant_params; }
const ObjectBelief* Episode::object_belief() const { return state_->search ? &state_->search->belief : nullptr; }
bool Episode::calibrated() const { return state_->summary.calibrated; }
std::string Episode::reason() const { return state_->summary.reason(); }
bool Episode::has_object() const { return state_->task.has_object; }
int Episode::steps_taken() const { return state_->task.step; }

void Episode::calibrate() {
  if (state_->summary.calibrated || state_->task.step > 0) return;
  stages::calibrate(setup_, *state_, world_, planner_.primitives());
}

void Episode::run() {
  if (setup_.config.calibration.enabled) calibrate();
  while (!done()) step();
}

const StepRecord& Episode::step() { return advance(nullptr, true); }

const StepRecord& Episode::step_with(Command u, bool routines) {
  const External e{u, -1};
  return advance(&e, routines);
}

const StepRecord& Episode::step_primitive(const std::string& name, bool routines) {
  const auto& primitives = planner_.primitives();
  for (size_t k = 0; k < primitives.size(); ++k)
    if (primitives[k].name == name) {
      const External e{primitives[k].command, static_cast<int>(k)};
      return advance(&e, routines);
    }
  throw InputError("step_primitive: no primitive named \"" + name + "\"");
}

const StepRecord& Episode::advance(const External* external, bool routines) {
  if (done()) return record_;
  // A step that throws part-way (a Python voice raising, say) has already integrated the scan,
  // decayed the visits and fed the progress monitor, but not counted itself: stepping again
  // would apply them twice. So it ends the episode; the caller sees the exception once.
  try {
    return advance_once(external, routines);
  } catch (const std::exception& e) {
    end_with_error(e.what());
    throw;
  } catch (...) {
    end_with_error("unknown exception");
    throw;
  }
}

void Episode::end_with_error(const std::string& message) {
  state_->task.done = true;
  state_->summary.success = false;
  state_->summary.end = EndReason::kError;
  // One line, as every other reason (a Python message may carry a traceback after it).
  state_->summary.error = message.substr(0, message.find('\n'));
}

namespace {

// The record of one step (a row of steps.csv), from what the stages returned.
void fill_record(StepRecord& r, int step, const Config& cfg, const EpisodeState& s, const PlanarState& start,
                 bool had_object, Vec2 goal, const stages::Decision& d, Command u, const stages::Transition& t,
                 const Planner& planner) {
  r.step = step;
  r.t = step * cfg.world.dt;
  r.phase = d.phase;
  r.state = start;
  r.command = u;
  r.blocked = t.blocked;
  r.policy.assign(d.policy);
  r.routine = d.routine;
  r.has_object = had_object;
  r.goal = goal;
  r.goal_distance = s.observation.goal_distance;
  r.goal_bearing = s.observation.goal_bearing;
  r.min_ray = s.observation.min_range;
  r.touch = s.observation.touch;
  r.planned = d.planned;
  r.observed = d.observed;
  r.primitive = d.primitive;
  r.commitment = d.commitment;
  r.voice_terms.clear();
  r.total = 0.0;
  r.policy_entropy = r.policy_logq = std::numeric_limits<double>::quiet_NaN();
  if (d.planned) {
    const Evaluation& e = planner.last_evaluation();
    const auto k = static_cast<size_t>(d.primitive);
    r.voice_terms.assign(e.weighted_row(k), e.weighted_row(k) + e.voices);
    r.total = e.total[k];
    if (e.has_posterior()) {
      r.policy_entropy = e.entropy;
      r.policy_logq = e.log_q[k];
    }
  }
  r.model = s.model;
  r.object_entropy = s.search ? s.search->belief.entropy_bits : 0.0;
}

}  // namespace

const StepRecord& Episode::advance_once(const External* external, bool routines) {
  using namespace stages;
  const EpisodeSetup& m = setup_;
  EpisodeState& s = *state_;
  const Config& cfg = m.config;
  const int step = s.task.step;  // this step's row
  // Without an outside choice the routines always act; with one, as the caller says.
  const bool routines_act = routines || external == nullptr;

  // Faults first, so the row's state is the one the robot senses and acts from this step (a
  // kidnap or slip shows as a jump between rows, not as rays cast from elsewhere).
  inject_faults(m, s, world_);
  const PlanarState start = s.plant;
  const bool had_object = s.task.has_object;

  const Vec2 cue = observe(m, s, world_);
  infer(m, s);
  const Vec2 goal = choose_goal(m, s, cue);
  monitor_progress(m, s, goal);
  const RoutineStarts started = trigger_routines(m, s, world_, routines_act);
  ExternalChoice outside;
  if (external) {
    outside.command = external->command;
    outside.policy = external->primitive >= 0
                         ? std::string_view(planner_.primitives()[static_cast<size_t>(external->primitive)].name)
                         : std::string_view("external");
    outside.primitive = external->primitive;
  }
  const auto decide_start = s.profile ? StepProfile::Clock::now() : StepProfile::Clock::time_point{};
  const Decision d = decide(m, s, world_, planner_, external ? &outside : nullptr, routines_act, observer_);
  if (s.profile) s.profile->add(d.planned || d.observed ? StepPart::kPlanner : StepPart::kRoutines, decide_start);
  const Command u = clip_command(d.command, cfg.plant.v_cmd_max, cfg.plant.omega_cmd_max);
  const Transition t = act(m, s, world_, u, d.grasp_event);
  adapt(m, s, t);
  switch_goal(s, d.grasp_event, step);
  check_done(m, s, step);
  if (s.summary.success && cfg.task.place_at_home) place_object(m, s, world_);
  account(s, step, started, t);

  fill_record(record_, step, cfg, s, start, had_object, goal, d, u, t, planner_);
  return record_;
}

EpisodeSummary Episode::summary() const {
  EpisodeSummary s = state_->summary;
  s.steps = state_->task.step;
  s.sim_time_s = state_->task.step * setup_.config.world.dt;
  s.model_final = state_->model;
  s.map = score_map(state_->belief, setup_.true_map);
  s.final_position = {state_->plant.x, state_->plant.y};
  s.ended_with_object = state_->task.has_object;
  s.closest_to_object_m = s.pickup_step >= 0 ? 0.0 : state_->trace.closest_to_object_m;
  s.recent = stages::recent_motion(state_->trace, *state_);
  // The last row's entropy, unless the stride sampled it already.
  if (state_->search && s.steps > 0 && (s.steps - 1) % kObjectEntropyEvery != 0)
    s.object_entropy.push_back(state_->search->belief.entropy_bits);
  if (state_->task.done) s.failure = stages::classify_failure(s, setup_.config);
  return s;
}

}  // namespace aif
