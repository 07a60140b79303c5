// GLSL 3.30 core sources of the renderer's three programs.
#pragma once

namespace aif::render::shaders {

// Lit solids (walls, furniture, robot, object): Lambert + hemisphere ambient + a little
// specular; `u_unlit` = 1 draws the flat colour (home disc, shadows, hit points).
inline constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_model;
uniform mat4 u_vp;
out vec3 v_normal;
out vec3 v_world;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_world = w.xyz;
  v_normal = mat3(transpose(inverse(u_model))) * a_normal;
  gl_Position = u_vp * w;
}
)";

inline constexpr const char* kLitFragment = R"(#version 330 core
in vec3 v_normal;
in vec3 v_world;
uniform vec4 u_color;
uniform vec3 u_light_dir;
uniform vec3 u_eye;
uniform int u_unlit;
out vec4 frag;
void main() {
  if (u_unlit == 1) { frag = u_color; return; }
  vec3 n = normalize(v_normal);
  float diffuse = max(dot(n, u_light_dir), 0.0);
  float sky = 0.5 + 0.5 * n.z;
  // A cheap highlight (x^8 by squaring): software rasterisers pay for pow().
  vec3 v = normalize(u_eye - v_world);
  float s = max(dot(n, normalize(u_light_dir + v)), 0.0);
  s *= s; s *= s; s *= s;
  vec3 c = u_color.rgb * (0.28 + 0.17 * sky + 0.62 * diffuse) + vec3(0.12 * s);
  frag = vec4(c, u_color.a);
}
)";

// The floor: a large quad; metre grid lines, the room's area lighter than outside, and
// optionally a belief map (an RGBA texture over the room) blended on top.
inline constexpr const char* kFloorVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
uniform mat4 u_vp;
out vec2 v_xy;
void main() {
  v_xy = a_pos.xy;
  gl_Position = u_vp * vec4(a_pos, 1.0);
}
)";

// `MAP` is defined (0 or 1) by the renderer: two variants, because a software rasteriser pays
// for a texture fetch even where a branch skips it.
inline constexpr const char* kFloorFragment = R"(
in vec2 v_xy;
uniform vec2 u_room;
uniform vec3 u_floor;
uniform sampler2D u_map;
out vec4 frag;
void main() {
  bool inside = all(greaterThanEqual(v_xy, vec2(0.0))) && all(lessThanEqual(v_xy, u_room));
  vec3 c = inside ? u_floor : u_floor * 0.55;
#if MAP
  if (inside) {
    vec4 m = texture(u_map, v_xy / u_room);
    c = mix(c, m.rgb, m.a);
  }
#endif
  // Metre grid, anti-aliased with the screen-space derivative.
  vec2 w = fwidth(v_xy);
  vec2 g = abs(fract(v_xy + 0.5) - 0.5) / max(w, vec2(1e-4));
  float line = 1.0 - clamp(min(g.x, g.y) - 0.5, 0.0, 1.0);
  c = mix(c, c * 0.55, 0.75 * line);
  frag = vec4(c, 1.0);
}
)";

// Overlays: per-vertex coloured triangles, unlit.
inline constexpr const char* kFlatVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec4 a_color;
uniform mat4 u_vp;
out vec4 v_color;
void main() {
  v_color = a_color;
  gl_Position = u_vp * vec4(a_pos, 1.0);
}
)";

inline constexpr const char* kFlatFragment = R"(#version 330 core
in vec4 v_color;
out vec4 frag;
void main() { frag = v_color; }
)";

}  // namespace aif::render::shaders
