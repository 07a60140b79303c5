// aif scene default | aif scene check FILE | aif scene random: print the built-in room, validate a
// scene file, or print a procedural room.
#include <cstdio>
#include <memory>
#include <string>

#include "aif/scene_io.hpp"
#include "commands.hpp"
#include "aif/printable.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {
struct SceneOptions {
  CommonOptions common;
  std::string check_path;
};
}  // namespace

Action register_scene(CLI::App& app) {
  auto o = std::make_shared<SceneOptions>();
  CLI::App* cmd = app.add_subcommand("scene", "print or check scenes");
  cmd->require_subcommand(1);
  CLI::App* def = cmd->add_subcommand("default", "print the default scene as YAML");
  CLI::App* check = cmd->add_subcommand("check", "validate a scene file against the config");
  check->add_option("file", o->check_path, "scene YAML file")->required();
  add_config_options(*check, o->common);
  const Action random = register_scene_random(*cmd);  // aif scene random (cmd_scene_random.cpp)
  const Action import = register_scene_import(*cmd);  // aif scene import (cmd_scene_import.cpp)
  return [o, def, check, random, import] {
    if (const int status = random(); status >= 0) return status;
    if (const int status = import(); status >= 0) return status;
    if (def->parsed()) {
      std::fputs(scene_to_yaml(default_scene()).c_str(), stdout);
      return 0;
    }
    if (check->parsed()) {
      const Config c = resolve_config(o->common);
      const Scene s = load_scene_file(o->check_path);
      validate_scene(s, c, o->check_path);
      std::printf("%s: ok (%zu obstacles)\n", printable(o->check_path).c_str(), s.obstacles.size());
    }
    return 0;
  };
}

}  // namespace aif::cli
