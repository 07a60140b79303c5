#include "aif/render/history.hpp"

#include <cstring>

namespace aif::render {

Phase parse_phase(const char* name) {
  if (!name) return Phase::kSeek;
  if (std::strcmp(name, "return") == 0) return Phase::kReturn;
  if (std::strcmp(name, "grasp") == 0) return Phase::kGrasp;
  if (std::strcmp(name, "post_pickup") == 0) return Phase::kPostPickup;
  if (std::strcmp(name, "escape") == 0) return Phase::kEscape;
  return Phase::kSeek;
}

const char* to_string(Phase p) {
  switch (p) {
    case Phase::kSeek: return "seek";
    case Phase::kReturn: return "return";
    case Phase::kGrasp: return "grasp";
    case Phase::kPostPickup: return "post_pickup";
    case Phase::kEscape: return "escape";
  }
  return "seek";
}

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
  steps_.reserve(static_cast<size_t>(episode.config().task.max_steps) + 1);
  last_.reset();
  pickup_.reset();
  initial_model_ = episode.config().model.initial;  // before calibration
  current_ = {episode.plant_state().x, episode.plant_state().y};
}

void History::record(const StepRecord& r, const Episode& episode) {
  HistoryStep h;
  h.position = {r.state.x, r.state.y};
  h.phase = parse_phase(r.phase);
  h.blocked = r.blocked;
  h.model = r.model;
  steps_.push_back(h);
  last_ = r;
  current_ = {episode.plant_state().x, episode.plant_state().y};
  if (!pickup_ && episode.has_object()) pickup_ = current_;
}

}  // namespace aif::render
