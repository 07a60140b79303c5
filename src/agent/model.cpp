#include "aif/model.hpp"

#include <cmath>

namespace aif {

PlanarState model_predict(const MotionParams& model, const PlanarState& s, Command u, double dt,
                          double drag_floor) {
  return motion_step(model, s, u, dt, drag_floor);
}

AdaptationResult model_adapt(MotionParams& m, const ModelConfig& cfg, const PlanarState& s_t,
                             Command u_t, const PlanarState& s_next, double drag_floor) {
  const double c = cfg.increment_clip;
  // Predictions (13)-(14) with the parameters before this update.
  const double drag = turn_drag(u_t.omega, m.d_turn, drag_floor);
  const double v_hat = m.a_v * s_t.v + m.b_v * u_t.v * drag;
  const double w_hat = m.a_w * s_t.omega + m.b_w * u_t.omega;

  AdaptationResult r;
  r.error_v = s_next.v - v_hat;          // (18)
  r.error_omega = s_next.omega - w_hat;  // (19)

  const double b_v_before = m.b_v;
  m.a_v += cfg.eta * clip(r.error_v * s_t.v, -c, c);                        // (20)
  m.b_v += cfg.eta * clip(r.error_v * sign(u_t.v) * drag, -c, c);           // (21)
  m.a_w += cfg.eta * clip(r.error_omega * s_t.omega, -c, c);                // (22)
  m.b_w += cfg.eta * clip(r.error_omega * sign(u_t.omega), -c, c);          // (23)

  // Turn drag: d v_hat / d d_turn = -b_v v_cmd |omega_cmd| while the drag is above its floor.
  const bool translating = std::abs(u_t.v) >= cfg.d_turn_min_v_cmd;
  const bool turning = std::abs(u_t.omega) >= cfg.d_turn_min_omega_cmd;
  const bool above_floor = 1.0 - m.d_turn * std::abs(u_t.omega) > drag_floor;
  if (translating && turning && above_floor) {
    m.d_turn -= cfg.eta * clip(r.error_v * sign(u_t.v) * b_v_before * std::abs(u_t.omega), -c, c);
    r.adapted_d_turn = true;
  }

  m.a_v = clip(m.a_v, cfg.min.a_v, cfg.max.a_v);
  m.b_v = clip(m.b_v, cfg.min.b_v, cfg.max.b_v);
  m.a_w = clip(m.a_w, cfg.min.a_w, cfg.max.a_w);
  m.b_w = clip(m.b_w, cfg.min.b_w, cfg.max.b_w);
  m.d_turn = clip(m.d_turn, cfg.min.d_turn, cfg.max.d_turn);
  return r;
}

double params_distance(const MotionParams& a, const MotionParams& b) {
  const double d[5] = {a.a_v - b.a_v, a.b_v - b.b_v, a.a_w - b.a_w, a.b_w - b.b_w,
                       a.d_turn - b.d_turn};
  double s = 0.0;
  for (double x : d) s += x * x;
  return std::sqrt(s);
}

}  // namespace aif
