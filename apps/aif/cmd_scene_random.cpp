// aif scene random: a procedural room (include/aif/random_scene.hpp) as scene YAML, on stdout or
// into --out FILE (written whole or not at all).
#include <cstdio>
#include <memory>
#include <string>

#include "aif/files.hpp"
#include "aif/oracle.hpp"
#include "aif/outputs.hpp"
#include "aif/random_scene.hpp"
#include "aif/scene_io.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "random_scene_options.hpp"

namespace aif::cli {

namespace {

struct SceneRandomOptions {
  CommonOptions common;
  RandomSceneOptions room;
  uint64_t seed = 0;
  std::string out;
};

// The config options that shape the room (robot radius, jitter), as given.
std::string config_args(const CommonOptions& c) {
  std::string out;
  if (!c.config_path.empty()) out += " --config " + c.config_path;
  for (const std::string& a : c.overrides) out += " --set " + a;
  return out;
}

// A comment that says how to make the same room again: the knobs the family reads. (The
// furnished family's line is the one rooms had before there were families, byte for byte.)
std::string provenance(const SceneRandomOptions& o, const RandomSceneConfig& p, const RandomSceneResult& r) {
  if (p.family != RoomFamily::kFurnished) {
    const std::string size = family_draws_own_size(p.family) ? ""
                             : " --room-width " + format_double(p.width) + " --room-height " + format_double(p.height);
    char buf[2048];
    std::snprintf(buf, sizeof buf,
                  "# aif scene random --family %s --seed %llu%s --min-gap %s --min-separation %s%s\n"
                  "# floor covered %.4f; %d draw(s)\n",
                  to_string(p.family), static_cast<unsigned long long>(o.seed), size.c_str(),
                  format_double(p.min_gap).c_str(), format_double(p.min_separation).c_str(),
                  config_args(o.common).c_str(), floor_coverage(r.scene), r.attempts);
    return buf;
  }
  const std::string clutter = p.clutter_max > p.clutter
                                  ? format_double(p.clutter) + ":" + format_double(p.clutter_max)
                                  : format_double(p.clutter);
  char buf[2048];
  std::snprintf(buf, sizeof buf,
                "# aif scene random --seed %llu --obstacles %d --clutter %s --min-gap %s --narrow-gaps %d"
                " --narrow-gap %s --dead-ends %d --room-width %s --room-height %s --min-separation %s"
                " --flush %s%s\n# clutter drawn %.4f, floor covered %.4f; %d draw(s)\n",
                static_cast<unsigned long long>(o.seed), p.obstacles, clutter.c_str(),
                format_double(p.min_gap).c_str(), p.narrow_gaps, format_double(p.narrow_gap).c_str(),
                p.dead_ends, format_double(p.width).c_str(), format_double(p.height).c_str(),
                format_double(p.min_separation).c_str(), format_double(p.flush_fraction).c_str(),
                config_args(o.common).c_str(), r.clutter, floor_coverage(r.scene), r.attempts);
  return buf;
}

}  // namespace

Action register_scene_random(CLI::App& scene) {
  auto o = std::make_shared<SceneRandomOptions>();
  CLI::App* cmd = scene.add_subcommand(
      "random", "print a procedural room (furniture of random size, place and yaw; home and object apart, "
                "joined by a collision-free path)");
  add_seed_option(*cmd, o->seed, "room seed: the same seed always gives the same room");
  cmd->add_option("--out", o->out, "write the scene to this file instead of stdout");
  add_random_scene_options(*cmd, o->room);
  add_config_options(*cmd, o->common);
  return [o, cmd]() -> int {
    if (!cmd->parsed()) return -1;
    if (!o->out.empty()) check_output_file(o->out, "--out " + o->out);  // before the work
    const Config config =
        resolve_config(o->common, [&](Config& c) { apply_random_scene_options(*cmd, o->room, c); });
    const RandomSceneResult r = random_scene(config, o->seed);
    validate_scene(r.scene, config, "random scene");
    const std::string text = provenance(*o, config.random_scene, r) + scene_to_yaml(r.scene);
    if (o->out.empty()) {
      std::fputs(text.c_str(), stdout);
    } else {
      AtomicFile f(o->out);
      f.write(text);
      f.commit();
    }
    return 0;
  };
}

}  // namespace aif::cli
