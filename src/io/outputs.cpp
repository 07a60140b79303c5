#include "aif/outputs.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/model.hpp"
#include "aif/version.hpp"

namespace aif {

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

namespace {
// The paper's five voices (planner.voices' default) keep their fixed place in steps.csv, before
// J_total and in the planner's order; any other voice (listed in planner.voices, or added from
// Python) gets its J_<name> column after `commitment` and `object_entropy`.
bool in_fixed_place(const Voice& v) {
  static const std::vector<std::string> paper = PlannerConfig{}.voices;
  return std::find(paper.begin(), paper.end(), v.name()) != paper.end();
}

void append_double(std::string& out, double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, res.ptr);
}
void append_int(std::string& out, long long x) {
  char buf[24];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  out.append(buf, res.ptr);
}
}  // namespace

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), target_(check_output_file(path_, path_)), tmp_(target_ + ".tmp") {
  file_ = open_temp_file(tmp_, path_);
  temp_ = TempPath(tmp_, false);
}

AtomicFile::~AtomicFile() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_.c_str());
  }
}

void AtomicFile::write(const char* data, size_t size) {
  if (size && std::fwrite(data, 1, size, file_) != size) {
    const int err = errno;
    throw_file_error(path_ + ": write failed", err);
  }
}

void AtomicFile::write(const std::string& text) { write(text.data(), text.size()); }

void AtomicFile::commit() {
  // A full disk often shows only here, when the buffered bytes are flushed or closed.
  int err = std::fflush(file_) == 0 ? 0 : errno;
  if (std::fclose(file_) != 0 && err == 0) err = errno;
  file_ = nullptr;
  if (err != 0) {
    std::remove(tmp_.c_str());
    throw_file_error(path_ + ": cannot write", err);
  }
  try {
    check_output_file(target_, path_);  // another program may have put something there meanwhile
  } catch (...) {
    std::remove(tmp_.c_str());
    throw;
  }
  if (std::rename(tmp_.c_str(), target_.c_str()) != 0) {
    err = errno;
    std::remove(tmp_.c_str());
    throw_file_error(path_ + ": cannot write", err);
  }
  temp_.release();
}

std::string steps_csv_header(const Planner& planner) {
  std::string h =
      "step,t,phase,x,y,theta,v,omega,v_cmd,omega_cmd,blocked,policy,has_object,goal_x,goal_y,"
      "goal_dist,goal_bearing,min_ray,touch";
  for (const auto& v : planner.voices())
    if (in_fixed_place(*v)) h += ",J_" + v->name();
  h += ",J_total,a_v,b_v,a_w,b_w,d_turn,commitment,object_entropy";
  for (const auto& v : planner.voices())
    if (!in_fixed_place(*v)) h += ",J_" + v->name();
  // With a policy precision, the posterior of each planned step.
  if (planner.precision()) h += ",policy_entropy,policy_logq";
  h += '\n';
  return h;
}

void append_steps_csv_row(std::string& o, const StepRecord& r, const Planner& planner) {
  append_int(o, r.step); o += ',';
  append_double(o, r.t); o += ',';
  o += to_string(r.phase); o += ',';
  for (double x : {r.state.x, r.state.y, r.state.theta, r.state.v, r.state.omega,
                   r.command.v, r.command.omega}) {
    append_double(o, x);
    o += ',';
  }
  o += r.blocked ? "1," : "0,";
  o += r.policy; o += ',';
  o += r.has_object ? "1," : "0,";
  for (double x : {r.goal.x, r.goal.y, r.goal_distance, r.goal_bearing, r.min_ray}) {
    append_double(o, x);
    o += ',';
  }
  o += r.touch ? '1' : '0';
  // Weighted voice terms of the chosen primitive; empty when a scripted routine acted.
  const auto& voices = planner.voices();
  auto term = [&](size_t m) {
    o += ',';
    if (r.planned && m < r.voice_terms.size()) append_double(o, r.voice_terms[m]);
  };
  for (size_t m = 0; m < voices.size(); ++m)
    if (in_fixed_place(*voices[m])) term(m);
  o += ',';
  if (r.planned) append_double(o, r.total);
  for (double x : {r.model.a_v, r.model.b_v, r.model.a_w, r.model.b_w, r.model.d_turn}) {
    o += ',';
    append_double(o, x);
  }
  o += ',';
  o += to_string(r.commitment);
  o += ',';
  append_double(o, r.object_entropy);
  for (size_t m = 0; m < voices.size(); ++m)
    if (!in_fixed_place(*voices[m])) term(m);
  if (planner.precision()) {  // empty where no posterior was formed (a routine acted)
    for (double x : {r.policy_entropy, r.policy_logq}) {
      o += ',';
      if (r.planned && !std::isnan(x)) append_double(o, x);
    }
  }
  o += '\n';
}

std::string candidates_csv_header(const Planner& planner) {
  std::string h = "step,candidate,primitive,v_cmd,omega_cmd";
  for (const auto& v : planner.voices()) h += ",raw_" + v->name();
  for (const auto& v : planner.voices()) h += ",J_" + v->name();
  h += ",J_total,chosen";
  if (planner.precision()) h += ",q";  // the policy posterior
  h += '\n';
  return h;
}

void append_candidates_csv_rows(std::string& o, const StepRecord& r, const Planner& planner) {
  if (!r.planned) return;
  const Evaluation& e = planner.last_evaluation();
  for (size_t k = 0; k < e.total.size(); ++k) {
    append_int(o, r.step); o += ',';
    append_int(o, static_cast<long long>(k)); o += ',';
    o += planner.primitives()[k].name; o += ',';
    append_double(o, planner.primitives()[k].command.v); o += ',';
    append_double(o, planner.primitives()[k].command.omega);
    for (size_t m = 0; m < e.voices; ++m) { o += ','; append_double(o, e.raw(k, m)); }
    for (size_t m = 0; m < e.voices; ++m) { o += ','; append_double(o, e.weighted(k, m)); }
    o += ',';
    append_double(o, e.total[k]);
    o += static_cast<int>(k) == r.primitive ? ",1" : ",0";
    if (planner.precision()) {
      o += ',';
      if (e.has_posterior()) append_double(o, e.q[k]);
    }
    o += '\n';
  }
}

nlohmann::ordered_json params_to_json(const MotionParams& p) {
  return {{"a_v", p.a_v}, {"b_v", p.b_v}, {"a_w", p.a_w}, {"b_w", p.b_w}, {"d_turn", p.d_turn}};
}

nlohmann::ordered_json summary_to_json(const EpisodeSummary& s, double wall_time_s) {
  nlohmann::ordered_json j;
  j["success"] = s.success;
  j["reason"] = s.reason();
  if (s.failure == FailureClass::kNone) j["failure"] = nullptr;
  else j["failure"] = to_string(s.failure);
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  j["pickup_step"] = s.pickup_step >= 0 ? nlohmann::ordered_json(s.pickup_step) : nullptr;
  j["home_step"] = s.home_step >= 0 ? nlohmann::ordered_json(s.home_step) : nullptr;
  j["steps_to_detection"] =
      s.detection_step >= 0 ? nlohmann::ordered_json(s.detection_step) : nullptr;
  j["path_length_m"] = s.path_length_m;
  j["blocked_steps"] = s.blocked_steps;
  j["escapes"] = s.escapes;
  j["grasp_attempts"] = s.grasp_attempts;
  j["seed"] = s.seed;
  j["wall_time_s"] = wall_time_s;
  j["steps_per_second"] = wall_time_s > 0 ? s.steps / wall_time_s : 0.0;
  j["home"] = {s.home.x, s.home.y};
  j["object_start"] = {s.object_start.x, s.object_start.y};
  j["start_heading"] = s.start_heading;
  j["plant"] = params_to_json(s.plant);
  j["model_initial"] = params_to_json(s.model_initial);
  j["model_calibrated"] = params_to_json(s.model_calibrated);
  j["model_final"] = params_to_json(s.model_final);
  // The final model is judged against the plant as it is at the end (a fault may change it).
  j["model_error"] = {{"initial", params_distance(s.model_initial, s.plant)},
                      {"calibrated", params_distance(s.model_calibrated, s.plant)},
                      {"final", params_distance(s.model_final, s.plant_final)}};
  if (!s.faults.empty()) {
    j["plant_final"] = params_to_json(s.plant_final);
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    for (const FaultEvent& f : s.faults)
      events.push_back({{"step", f.step}, {"kind", to_string(f.kind)}, {"x", f.where.x}, {"y", f.where.y}});
    j["faults"] = events;
  }
  j["calibration"] = {{"enabled", s.calibrated},
                      {"transitions", s.calibration.transitions},
                      {"blocked", s.calibration.blocked}};
  j["map"] = {{"precision", s.map.precision},
              {"recall", s.map.recall},
              {"observed_cells", s.map.observed_cells},
              {"true_positive", s.map.true_positive},
              {"false_positive", s.map.false_positive},
              {"false_negative", s.map.false_negative}};
  if (s.placed_object) {
    const ObjectPose& o = *s.placed_object;
    j["placed_object"] = {{"x", o.x}, {"y", o.y}, {"z", o.z},
                          {"distance_to_home", distance({o.x, o.y}, s.home)}};
  }
  // The build that made it (constant within a build, so the file stays deterministic).
  j["aif_version"] = version();
  j["aif_commit"] = source_commit();
  return j;
}

std::string pgm_image(const GridGeometry& g, const std::vector<double>& values, double lo,
                      double hi, bool invert) {
  std::string img = "P5\n" + std::to_string(g.nx) + " " + std::to_string(g.ny) + "\n255\n";
  for (int j = g.ny - 1; j >= 0; --j)
    for (int i = 0; i < g.nx; ++i) {
      double f = (values[static_cast<size_t>(g.index(i, j))] - lo) / (hi - lo);
      f = std::clamp(f, 0.0, 1.0);
      if (invert) f = 1.0 - f;
      img += static_cast<char>(static_cast<unsigned char>(std::lround(f * 255.0)));
    }
  return img;
}

void write_maps(const std::string& dir, const Belief& b) {
  const GridGeometry& g = b.grid;
  namespace fs = std::filesystem;
  auto put = [&](const std::string& name, const std::string& data) {
    AtomicFile f((fs::path(dir) / name).string());
    f.write(data);
    f.commit();
  };
  // map_server "trinary": dark = occupied (p > 0.65), light = free (p < 0.196).
  put("map.pgm", pgm_image(g, b.occupancy, 0.0, 1.0, true));
  put("map.yaml", "image: map.pgm\nmode: trinary\nresolution: " + format_double(g.cell_w()) +
                      "\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\n"
                      "free_thresh: 0.196\n");
  put("uncertainty.pgm", pgm_image(g, b.uncertainty, 0.0, 1.0, true));
  double vmax = 0.0;
  for (double v : b.visits) vmax = std::max(vmax, v);
  put("visits.pgm", pgm_image(g, b.visits, 0.0, vmax > 0 ? vmax : 1.0, true));
}

}  // namespace aif
