#include "aif/render/history.hpp"

#include <algorithm>
#include <cstddef>

#include "routines/grasp.hpp"

namespace aif::render {

BodyState capture_bodies(const Episode& e) {
  BodyState b;
  b.robot = e.plant_state().pose();
  b.arm_extension = e.grasp().arm_extension;
  b.finger_gap = e.grasp().finger_gap;
  b.object = e.world().object_pose();
  b.holding = e.world().object_held();
  return b;
}

BodyState interpolate(const BodyState& a, const BodyState& b, double f) {
  auto mix = [f](double x, double y) { return x + f * (y - x); };
  BodyState r = b;
  r.robot.x = mix(a.robot.x, b.robot.x);
  r.robot.y = mix(a.robot.y, b.robot.y);
  r.robot.theta = wrap_angle(a.robot.theta + f * wrap_angle(b.robot.theta - a.robot.theta));
  r.arm_extension = mix(a.arm_extension, b.arm_extension);
  r.finger_gap = mix(a.finger_gap, b.finger_gap);
  r.object.x = mix(a.object.x, b.object.x);
  r.object.y = mix(a.object.y, b.object.y);
  r.object.z = mix(a.object.z, b.object.z);
  r.object.yaw = wrap_angle(a.object.yaw + f * wrap_angle(b.object.yaw - a.object.yaw));
  return r;
}

void History::reset(const Episode& episode) {
  steps_.clear();
  // A typical episode's worth up front; a huge task.max_steps must not allocate it all before
  // the first step (the vector grows as the episode really runs).
  constexpr size_t kReserveSteps = 4096;
  steps_.reserve(std::min(static_cast<size_t>(std::max(episode.config().task.max_steps, 0)) + 1,
                          kReserveSteps));
  last_.reset();
  initial_model_ = episode.config().model.initial;  // before calibration
  initial_plant_ = episode.plant_params();
  current_ = {episode.plant_state().x, episode.plant_state().y};
}

void History::record(const StepRecord& r, const Episode& episode) {
  HistoryStep h;
  h.position = {r.state.x, r.state.y};
  h.phase = r.phase;
  h.blocked = r.blocked;
  h.model = r.model;
  h.plant = episode.plant_params();
  steps_.push_back(h);
  last_ = r;
  current_ = {episode.plant_state().x, episode.plant_state().y};
}

}  // namespace aif::render
