#include "random_scene_options.hpp"

#include <cmath>
#include <cstdlib>

#include "aif/error.hpp"

namespace aif::cli {

namespace {

double parse_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(x))
    throw InputError("--clutter " + what + ": expected a floor fraction X or a range LO:HI, e.g. 0.12 or 0.05:0.25");
  return x;
}

}  // namespace

void add_random_scene_options(CLI::App& cmd, RandomSceneOptions& o) {
  const RandomSceneParams d;
  const std::string g = "random scenes";
  cmd.add_option("--obstacles", o.params.obstacles, "furniture boxes per room")
      ->default_val(d.obstacles)->group(g);
  cmd.add_option("--clutter", o.clutter, "floor fraction covered by furniture, X or a range LO:HI (default 0.12)")
      ->group(g);
  cmd.add_option("--min-gap", o.params.min_gap,
                 "narrowest opening between boxes or a box and a wall, unless flush (m)")
      ->default_val(d.min_gap)->group(g);
  cmd.add_option("--narrow-gaps", o.params.narrow_gaps, "boxes placed with a narrow opening to a neighbour")
      ->default_val(d.narrow_gaps)->group(g);
  cmd.add_option("--narrow-gap", o.params.narrow_gap, "width of those narrow openings (m)")
      ->default_val(d.narrow_gap)->group(g);
  cmd.add_option("--dead-ends", o.params.dead_ends, "U-shaped traps across the way home -> object (0-4)")
      ->default_val(d.dead_ends)->group(g);
  cmd.add_option("--room-width", o.params.width, "room extent along x (m)")->default_val(d.width)->group(g);
  cmd.add_option("--room-height", o.params.height, "room extent along y (m)")->default_val(d.height)->group(g);
  cmd.add_option("--min-separation", o.params.min_separation, "home-object distance at least (m)")
      ->default_val(d.min_separation)->group(g);
  cmd.add_option("--flush", o.params.flush_fraction, "share of boxes pushed flush against a wall")
      ->default_val(d.flush_fraction)->group(g);
}

std::string given_random_scene_option(const CLI::App& cmd) {
  for (const char* name : {"--obstacles", "--clutter", "--min-gap", "--narrow-gaps", "--narrow-gap", "--dead-ends",
                           "--room-width", "--room-height", "--min-separation", "--flush"})
    if (cmd.count(name) > 0) return name;
  return "";
}

RandomSceneParams resolve_random_scene(const RandomSceneOptions& o) {
  RandomSceneParams p = o.params;
  if (!o.clutter.empty()) {
    const size_t colon = o.clutter.find(':');
    if (colon == std::string::npos) {
      p.clutter = parse_number(o.clutter, o.clutter);
      p.clutter_max = -1.0;
    } else {
      p.clutter = parse_number(o.clutter.substr(0, colon), o.clutter);
      p.clutter_max = parse_number(o.clutter.substr(colon + 1), o.clutter);
      if (p.clutter_max < p.clutter) throw InputError("--clutter " + o.clutter + ": expected LO <= HI");
    }
  }
  return p;
}

}  // namespace aif::cli
