#include "aif/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "io/palette.hpp"
#include "world/robot_geometry.hpp"
#include "render/gl_objects.hpp"
#include "render/shaders.hpp"
#include "episode/episode_state.hpp"

namespace aif::render {

const char* to_string(FloorMap m) {
  switch (m) {
    case FloorMap::kNone: return "none";
    case FloorMap::kOccupancy: return "occupancy";
    case FloorMap::kUncertainty: return "uncertainty";
    case FloorMap::kVisits: return "visits";
    case FloorMap::kObject: return "object";
  }
  return "none";
}

std::optional<FloorMap> parse_floor_map(const std::string& s) {
  for (const FloorMap m : {FloorMap::kNone, FloorMap::kOccupancy, FloorMap::kUncertainty, FloorMap::kVisits,
                           FloorMap::kObject})
    if (s == to_string(m)) return m;
  return std::nullopt;
}

std::optional<Overlays> parse_overlays(const std::string& list) {
  Overlays o;
  o.rays = o.rollouts = o.trail = false;
  if (list == "none") return o;
  if (list.empty()) return std::nullopt;
  size_t start = 0;
  for (;;) {
    const size_t end = list.find(',', start);
    const std::string item = list.substr(start, end == std::string::npos ? std::string::npos : end - start);
    if (item == "rays")
      o.rays = true;
    else if (item == "rollouts")
      o.rollouts = true;
    else if (item == "trail")
      o.trail = true;
    else
      return std::nullopt;
    if (end == std::string::npos) return o;
    start = end + 1;
  }
}

namespace {

Rgba rgba(const palette::Rgb& c, float a = 1.0f) { return {c[0], c[1], c[2], a}; }
Vec3f v3(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

// Heights of the overlays above the floor (m): trail, home disc, rollouts above the robot.
constexpr float kTrailZ = 0.006f;
constexpr float kHomeZ = 0.003f;

struct Box {
  Vec3f center, size;
  float yaw = 0.0f;
  palette::Rgb color;
};

// Does the segment a -> b pass through the box? (Slab test in the box's frame.)
bool segment_hits_box(Vec3f a, Vec3f b, const Box& box) {
  const float c = std::cos(-box.yaw), s = std::sin(-box.yaw);
  auto local = [&](Vec3f p) {
    const Vec3f d = p - box.center;
    return Vec3f{c * d.x - s * d.y, s * d.x + c * d.y, d.z};
  };
  const Vec3f p = local(a), q = local(b), d = q - p;
  float t0 = 0.0f, t1 = 1.0f;
  const float pa[3] = {p.x, p.y, p.z}, da[3] = {d.x, d.y, d.z};
  const float half[3] = {0.5f * box.size.x, 0.5f * box.size.y, 0.5f * box.size.z};
  for (int k = 0; k < 3; ++k) {
    if (std::fabs(da[k]) < 1e-9f) {
      if (std::fabs(pa[k]) > half[k]) return false;
      continue;
    }
    float u = (-half[k] - pa[k]) / da[k], v = (half[k] - pa[k]) / da[k];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

struct Renderer::Impl {
  Config config;
  Scene scene;
  ArmGeometry arm;

  // GL names are members that free themselves (gl::Name), so a constructor that throws part
  // way (a shader that does not compile) leaks none of those made before it.
  struct FloorProgram {
    gl::Program id;
    GLint vp = -1, room = -1, color = -1, map = -1;
  };
  gl::Program lit, flat;
  FloorProgram floor_plain, floor_map;  // without / with a belief map
  GLint lit_model = -1, lit_vp = -1, lit_color = -1, lit_light = -1, lit_eye = -1, lit_unlit = -1;
  GLint flat_vp = -1;
  gl::Mesh cube, cylinder, sphere, disc, ring, floor_quad;
  gl::ColorBatch batch;
  gl::Texture map_texture;
  std::vector<uint8_t> map_pixels;
  std::vector<Box> statics;  // walls and furniture

  Impl(const Config& c, const Scene& s) : config(c), scene(s) {
    lit = gl::make_program(shaders::kLitVertex, shaders::kLitFragment);
    for (int with_map = 0; with_map < 2; ++with_map) {
      const std::string fragment = std::string("#version 330 core\n#define MAP ") +
                                   (with_map ? "1" : "0") + "\n" + shaders::kFloorFragment;
      FloorProgram& f = with_map ? floor_map : floor_plain;
      f.id = gl::make_program(shaders::kFloorVertex, fragment.c_str());
      f.vp = glGetUniformLocation(f.id.get(), "u_vp");
      f.room = glGetUniformLocation(f.id.get(), "u_room");
      f.color = glGetUniformLocation(f.id.get(), "u_floor");
      f.map = glGetUniformLocation(f.id.get(), "u_map");
    }
    flat = gl::make_program(shaders::kFlatVertex, shaders::kFlatFragment);
    lit_model = glGetUniformLocation(lit.get(), "u_model");
    lit_vp = glGetUniformLocation(lit.get(), "u_vp");
    lit_color = glGetUniformLocation(lit.get(), "u_color");
    lit_light = glGetUniformLocation(lit.get(), "u_light_dir");
    lit_eye = glGetUniformLocation(lit.get(), "u_eye");
    lit_unlit = glGetUniformLocation(lit.get(), "u_unlit");
    flat_vp = glGetUniformLocation(flat.get(), "u_vp");

    cube = gl::upload(gl::cube_mesh());
    cylinder = gl::upload(gl::cylinder_mesh(40));
    sphere = gl::upload(gl::sphere_mesh(16, 10));
    disc = gl::upload(gl::disc_mesh(64));
    ring = gl::upload(gl::ring_mesh(64, 0.93f));
    {
      gl::MeshData q;
      const float m = 4.0f, w = static_cast<float>(s.width), h = static_cast<float>(s.height);
      for (const auto& [x, y] : {std::pair{-m, -m}, {w + m, -m}, {w + m, h + m}, {-m, h + m}})
        q.add_vertex({x, y, 0.0f}, {0, 0, 1});
      q.indices = {0, 1, 2, 0, 2, 3};
      floor_quad = gl::upload(q);
    }
    batch.create();

    map_texture = gl::Texture::generate();
    glBindTexture(GL_TEXTURE_2D, map_texture.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

    // Walls outside [0, W] x [0, H] (the x-walls cover the corners), then the furniture.
    const double t = s.wall_thickness, wh = s.wall_height, W = s.width, H = s.height;
    statics.push_back({v3(0.5 * W, -0.5 * t, 0.5 * wh), v3(W + 2 * t, t, wh), 0, palette::kWalls});
    statics.push_back({v3(0.5 * W, H + 0.5 * t, 0.5 * wh), v3(W + 2 * t, t, wh), 0, palette::kWalls});
    statics.push_back({v3(-0.5 * t, 0.5 * H, 0.5 * wh), v3(t, H, wh), 0, palette::kWalls});
    statics.push_back({v3(W + 0.5 * t, 0.5 * H, 0.5 * wh), v3(t, H, wh), 0, palette::kWalls});
    for (const Obstacle& o : s.obstacles)
      statics.push_back({v3(o.center[0], o.center[1], 0.5 * o.height),
                         v3(o.size[0], o.size[1], o.height),
                         static_cast<float>(deg_to_rad(o.yaw_deg)), palette::kFurniture});
  }

  void solid(const gl::Mesh& mesh, const Mat4& model, Rgba color, bool unlit = false) {
    glUniformMatrix4fv(lit_model, 1, GL_FALSE, model.data());
    glUniform4f(lit_color, color.r, color.g, color.b, color.a);
    glUniform1i(lit_unlit, unlit ? 1 : 0);
    mesh.draw();
  }

  void box(const Mat4& frame, Vec3f center, Vec3f size, Rgba color, float yaw = 0.0f) {
    solid(cube, frame * Mat4::translation(center) * Mat4::rotation_z(yaw) * Mat4::scale(size),
          color);
  }

  void draw_robot(const BodyState& b) {
    const RobotConfig& r = config.robot;
    const auto rad = static_cast<float>(r.radius), h = static_cast<float>(r.height);
    const Mat4 base = Mat4::translation(v3(b.robot.x, b.robot.y, 0.0)) *
                      Mat4::rotation_z(static_cast<float>(b.robot.theta));
    // Body: a cylinder lifted over its wheels, a lighter top plate and a sensor head.
    const float bottom = 0.03f;
    solid(cylinder,
          base * Mat4::translation({0, 0, 0.5f * (bottom + h)}) *
              Mat4::scale({rad, rad, h - bottom}),
          rgba(palette::kRobotBody));
    solid(cylinder,
          base * Mat4::translation({0, 0, h + 0.006f}) * Mat4::scale({rad * 0.86f, rad * 0.86f, 0.012f}),
          rgba(palette::kRobotBody, 1.0f));
    solid(cylinder,
          base * Mat4::translation({0.45f * rad, 0, h + 0.03f}) * Mat4::scale({0.035f, 0.035f, 0.04f}),
          rgba(palette::kFingers));
    // Two drive wheels (axis along the robot's y) and a rear caster.
    const float wheel_r = 0.05f, wheel_w = 0.028f;
    for (const float side : {-1.0f, 1.0f})
      solid(cylinder,
            base * Mat4::translation({0, side * (rad + 0.5f * wheel_w + 0.002f), wheel_r}) *
                Mat4::rotation_x(1.5707963f) * Mat4::scale({wheel_r, wheel_r, wheel_w}),
            rgba(palette::kWheels));
    solid(sphere, base * Mat4::translation({-0.65f * rad, 0, 0.022f}) * Mat4::scale({0.022f, 0.022f, 0.022f}),
          rgba(palette::kWheels));
    // Arm from its root to the tip, then the two fingers ahead of the tip.
    const double tip = tip_forward(r, arm, b.arm_extension);
    const auto arm_len = static_cast<float>(std::max(tip - arm.base_x, 1e-3));
    const auto az = static_cast<float>(arm.z), aw = static_cast<float>(arm.width);
    box(base, {static_cast<float>(arm.base_x) + 0.5f * arm_len, 0, az}, {arm_len, aw, aw},
        rgba(palette::kRobotTrim));
    const auto fl = static_cast<float>(arm.finger_length), ft = static_cast<float>(arm.finger_thickness);
    const auto fh = static_cast<float>(arm.finger_height);
    const float fy = static_cast<float>(0.5 * b.finger_gap) + 0.5f * ft;
    // A cross bar at the tip holds both fingers.
    box(base, {static_cast<float>(tip) + 0.5f * ft, 0, az}, {ft, 2.0f * fy + ft, 0.6f * fh},
        rgba(palette::kFingers));
    for (const float side : {-1.0f, 1.0f})
      box(base, {static_cast<float>(tip) + 0.5f * fl, side * fy, az}, {fl, ft, fh},
          rgba(palette::kFingers));
  }

  void draw_object(const BodyState& b) {
    const auto s = static_cast<float>(config.object.size);
    box(Mat4::identity(), v3(b.object.x, b.object.y, b.object.z), {s, s, s}, rgba(palette::kObject),
        static_cast<float>(b.object.yaw));
  }

  // `object`: the object search's belief (null with the object's place given: nothing drawn).
  void update_map_texture(const Belief& belief, const ObjectBelief* object, FloorMap which) {
    const GridGeometry& g = belief.grid;
    map_pixels.assign(static_cast<size_t>(g.size()) * 4, 0);
    double vmax = 1e-9;
    if (which == FloorMap::kVisits)
      for (double v : belief.visits) vmax = std::max(vmax, v);
    // The object belief relative to its largest cell, by the square root (as the top-down
    // figure): where the object may still be stands out, cells seen empty fade.
    const bool object_map = which == FloorMap::kObject && object &&
                            object->probability.size() == static_cast<size_t>(g.size());
    double pmax = 0.0;
    if (object_map)
      for (double p : object->probability) pmax = std::max(pmax, p);
    for (int k = 0; k < g.size(); ++k) {
      float r = 0, gg = 0, bb = 0, a = 0;
      const auto ku = static_cast<size_t>(k);
      switch (which) {
        case FloorMap::kOccupancy: {
          const double p = belief.occupancy[ku];
          if (p >= 0.5) {
            r = gg = bb = 0.08f;
            a = static_cast<float>(std::min(1.0, (p - 0.5) * 2.0) * 0.92);
          } else {
            r = gg = bb = 1.0f;
            a = static_cast<float>((0.5 - p) * 2.0 * 0.6);
          }
          break;
        }
        case FloorMap::kUncertainty:
          r = 0.55f, gg = 0.22f, bb = 0.80f;
          a = static_cast<float>(0.65 * belief.uncertainty[ku]);
          break;
        case FloorMap::kVisits: {
          const double t = std::sqrt(belief.visits[ku] / vmax);
          r = 1.0f, gg = static_cast<float>(0.9 - 0.75 * t), bb = 0.1f;
          a = belief.visits[ku] > 1e-3 ? static_cast<float>(0.2 + 0.7 * t) : 0.0f;
          break;
        }
        case FloorMap::kObject:
          if (object_map && pmax > 0.0) {
            r = palette::kObjectBelief[0], gg = palette::kObjectBelief[1], bb = palette::kObjectBelief[2];
            a = static_cast<float>(0.75 * std::sqrt(std::max(0.0, object->probability[ku]) / pmax));
          }
          break;
        case FloorMap::kNone: break;
      }
      uint8_t* px = &map_pixels[ku * 4];
      px[0] = static_cast<uint8_t>(255.0f * r);
      px[1] = static_cast<uint8_t>(255.0f * gg);
      px[2] = static_cast<uint8_t>(255.0f * bb);
      px[3] = static_cast<uint8_t>(255.0f * a);
    }
    glBindTexture(GL_TEXTURE_2D, map_texture.get());
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Row j of the grid is y; texture t = y / H: the grid's row-major order is the texture's.
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, g.nx, g.ny, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 map_pixels.data());
  }

  void build_trail(const History& history, Vec2 now) {
    const auto& steps = history.steps();
    if (steps.empty()) return;
    const float w = 0.028f;
    for (size_t k = 0; k < steps.size(); ++k) {
      const Vec2 a = steps[k].position;
      const Vec2 b = k + 1 < steps.size() ? steps[k + 1].position : now;
      const auto& c = palette::kPhase[static_cast<size_t>(steps[k].phase)];
      batch.segment(v3(a.x, a.y, kTrailZ), v3(b.x, b.y, kTrailZ), w, rgba(c, 0.9f));
    }
    for (const HistoryStep& s : steps)
      if (s.blocked) batch.disc(v3(s.position.x, s.position.y, kTrailZ + 0.001), 0.03f, {0.1f, 0.1f, 0.1f, 0.85f}, 8);
  }

  void build_rays(const Episode& e, const StepRecord& last) {
    const auto& ranges = e.observation().ranges;
    const auto z = static_cast<float>(config.robot.sensor_height);
    const Pose2 p = last.state.pose();
    const RayDirections direction(e.ray_fan(), p.theta, e.config().world.fan_by_rotation);
    for (size_t i = 0; i < ranges.size() && i < direction.size(); ++i) {
      const Vec2 u = direction(i);
      const Vec3f from = v3(p.x, p.y, z);
      const Vec3f to = v3(p.x + ranges[i] * u.x, p.y + ranges[i] * u.y, z);
      const bool hit = ranges[i] < config.sensing.range - 1e-9;
      batch.segment(from, to, 0.01f, rgba(palette::kRay, hit ? 0.55f : 0.25f));
    }
  }

  void draw_ray_hits(const Episode& e, const StepRecord& last) {
    const auto& ranges = e.observation().ranges;
    const auto z = static_cast<float>(config.robot.sensor_height);
    const Pose2 p = last.state.pose();
    const RayDirections direction(e.ray_fan(), p.theta, e.config().world.fan_by_rotation);
    for (size_t i = 0; i < ranges.size() && i < direction.size(); ++i) {
      if (ranges[i] >= config.sensing.range - 1e-9) continue;
      const Vec2 u = direction(i);
      solid(sphere,
            Mat4::translation(v3(p.x + ranges[i] * u.x, p.y + ranges[i] * u.y, z)) *
                Mat4::scale({0.03f, 0.03f, 0.03f}),
            rgba(palette::kRayHit), true);
    }
  }

  // The candidate rollouts float just above the robot's top, so the part of each that lies
  // over the body stays visible (5 steps of 1/30 s: from nothing for a pivot to about a metre
  // at full speed).
  void build_rollouts(const Episode& e, const StepRecord& last) {
    const auto& rollouts = e.planner().rollouts();
    const Evaluation& ev = e.planner().last_evaluation();
    if (rollouts.empty() || ev.total.size() != rollouts.size()) return;
    const float z = static_cast<float>(config.robot.height) + 0.03f;
    const auto [lo_it, hi_it] = std::minmax_element(ev.total.begin(), ev.total.end());
    const double lo = *lo_it, span = std::max(*hi_it - *lo_it, 1e-9);
    auto one = [&](size_t k, bool chosen) {
      const Rollout& r = rollouts[k];
      const double t = (ev.total[k] - lo) / span;  // 0 best .. 1 worst
      const Rgba c = chosen ? rgba(palette::kChosen)
                            : Rgba{static_cast<float>(0.25 + 0.7 * t), static_cast<float>(0.85 - 0.6 * t), 0.35f, 0.85f};
      const float w = chosen ? 0.022f : 0.01f;
      const float zz = chosen ? z + 0.004f : z;
      Vec3f prev = v3(last.state.x, last.state.y, zz);
      for (const PlanarState& s : r.states) {
        const Vec3f p = v3(s.x, s.y, zz);
        batch.segment(prev, p, w, c);
        prev = p;
      }
      if (r.states.empty()) return;
      // The predicted final heading as a short tick, and a dot at the end.
      const PlanarState& f = r.states.back();
      const double tick = chosen ? 0.09 : 0.06;
      batch.segment(prev, v3(f.x + tick * std::cos(f.theta), f.y + tick * std::sin(f.theta), zz), 0.5f * w + 0.004f, c);
      batch.disc(prev, chosen ? 0.018f : 0.011f, c, 10);
    };
    for (size_t k = 0; k < rollouts.size(); ++k)
      if (static_cast<int>(k) != last.primitive) one(k, false);
    if (last.primitive >= 0 && static_cast<size_t>(last.primitive) < rollouts.size())
      one(static_cast<size_t>(last.primitive), true);
  }
};

Renderer::Renderer(const Config& config, const Scene& scene)
    : impl_(std::make_unique<Impl>(config, scene)) {}

Renderer::~Renderer() = default;

void Renderer::draw(const FrameInput& frame, const Overlays& overlays, const CameraMatrices& cam,
                    const Viewport& vp) {
  Impl& d = *impl_;
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(vp.x, vp.y, vp.width, vp.height);
  glClearColor(0.20f, 0.22f, 0.25f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);

  const Episode& e = frame.episode;
  const std::optional<StepRecord>& last = frame.history.last();

  // Floor (with the belief map).
  const bool map_on = overlays.map != FloorMap::kNone;
  const Impl::FloorProgram& fp = map_on ? d.floor_map : d.floor_plain;
  glUseProgram(fp.id.get());
  glUniformMatrix4fv(fp.vp, 1, GL_FALSE, cam.view_projection.data());
  glUniform2f(fp.room, static_cast<float>(d.scene.width), static_cast<float>(d.scene.height));
  glUniform3f(fp.color, palette::kFloor[0], palette::kFloor[1], palette::kFloor[2]);
  if (map_on) {
    d.update_map_texture(e.belief(), e.state().search ? &e.state().search->belief : nullptr, overlays.map);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, d.map_texture.get());
    glUniform1i(fp.map, 0);
  }
  // Pull the floor back in depth so coplanar overlays drawn just above it always win.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(1.0f, 1.0f);
  d.floor_quad.draw();
  glDisable(GL_POLYGON_OFFSET_FILL);

  // Opaque solids.
  glUseProgram(d.lit.get());
  glUniformMatrix4fv(d.lit_vp, 1, GL_FALSE, cam.view_projection.data());
  const Vec3f light = normalize({0.35f, 0.25f, 1.0f});
  glUniform3f(d.lit_light, light.x, light.y, light.z);
  glUniform3f(d.lit_eye, cam.eye.x, cam.eye.y, cam.eye.z);
  // Furniture or walls between the camera and the robot are drawn ghosted, after everything
  // else, so the robot and the overlays stay in view.
  const Vec3f robot_top = v3(frame.bodies.robot.x, frame.bodies.robot.y, d.config.robot.height);
  const Vec3f eye = cam.orthographic ? robot_top - cam.forward * 30.0f : cam.eye;
  std::vector<const Box*> ghosts;
  for (const Box& b : d.statics) {
    if (segment_hits_box(eye, robot_top, b))
      ghosts.push_back(&b);
    else
      d.box(Mat4::identity(), b.center, b.size, rgba(b.color), b.yaw);
  }
  d.draw_robot(frame.bodies);
  d.draw_object(frame.bodies);
  if (overlays.rays && last) d.draw_ray_hits(e, *last);

  // Transparent floor decals (the home zone, the blob shadow), then the overlays: the trail,
  // the ray fan and the rollouts, one batch in one draw.
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  const Vec2 home = e.home();
  const auto goal_r = static_cast<float>(d.config.task.goal_radius);
  d.solid(d.disc, Mat4::translation(v3(home.x, home.y, kHomeZ)) * Mat4::scale({goal_r, goal_r, 1}),
          rgba(palette::kHome, 0.28f), true);
  d.solid(d.ring, Mat4::translation(v3(home.x, home.y, kHomeZ + 0.001)) * Mat4::scale({goal_r, goal_r, 1}),
          rgba(palette::kHome, 0.95f), true);
  const auto shadow_r = static_cast<float>(d.config.robot.radius * 1.08);
  d.solid(d.disc,
          Mat4::translation(v3(frame.bodies.robot.x, frame.bodies.robot.y, 0.002)) *
              Mat4::scale({shadow_r, shadow_r, 1}),
          {0, 0, 0, 0.28f}, true);

  glUseProgram(d.flat.get());
  glUniformMatrix4fv(d.flat_vp, 1, GL_FALSE, cam.view_projection.data());
  d.batch.clear();
  if (overlays.trail) d.build_trail(frame.history, frame.history.current_position());
  if (overlays.rays && last) d.build_rays(e, *last);
  if (overlays.rollouts && last && last->planned) d.build_rollouts(e, *last);
  d.batch.upload();
  d.batch.draw(0, d.batch.size());

  // The ghosts last: they write depth (one translucent layer per pixel), and overlays drawn
  // after them would fail the depth test wherever a ghost covers them, which is exactly where
  // the ghost was meant to let them show through.
  if (!ghosts.empty()) {
    glUseProgram(d.lit.get());
    // Depth first, then colour where the depth matches.
    glDepthMask(GL_TRUE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    for (const Box* b : ghosts) d.box(Mat4::identity(), b->center, b->size, rgba(b->color), b->yaw);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_EQUAL);
    for (const Box* b : ghosts) d.box(Mat4::identity(), b->center, b->size, rgba(b->color, 0.22f), b->yaw);
    glDepthFunc(GL_LEQUAL);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace aif::render
