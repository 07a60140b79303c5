// aif scene import --format houseexpo|r2v FILE_OR_DIR --out FILE_OR_DIR: real floor plans as
// scenes (include/aif/floorplan.hpp). One plan gives one scene file; a folder of plans (searched
// through its subfolders) gives a folder of scene files, which appears whole or not at all.
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/floorplan.hpp"
#include "aif/outputs.hpp"
#include "aif/scene_io.hpp"
#include "commands.hpp"
#include "common.hpp"

namespace aif::cli {

namespace {

namespace fs = std::filesystem;

struct SceneImportOptions {
  CommonOptions common;
  std::string format, input, out;
  uint64_t seed = 0;
  double min_path = 3.0;
  double px_per_m = 0.0;
  double door_width = 0.8;
  double wall_thickness = 0.1;
  double step = 0.1;
  std::string narrow_doors = "close";
  bool skip_refused = false;
};

bool is_scene_file(const fs::directory_entry& e) {
  std::error_code ec;
  return e.is_regular_file(ec) && e.path().extension() == ".yaml";
}
const StagedFolder::Contents kSceneFolder{is_scene_file, "a scene file (*.yaml)"};

// Every plan file under `dir` (subfolders too), sorted.
void find_plans(const fs::path& dir, const std::string& extension, std::vector<fs::path>& out) {
  for (const fs::directory_entry& e : list_folder(dir.string())) {
    std::error_code ec;
    if (e.is_directory(ec)) find_plans(e.path(), extension, out);
    else if (e.is_regular_file(ec) && e.path().extension() == extension) out.push_back(e.path());
  }
}

// A plan's scene file in the output folder: its path below the input folder, '/' as '_'.
std::string scene_name(const fs::path& plan, const fs::path& root) {
  std::string name = plan.lexically_relative(root).replace_extension(".yaml").string();
  for (char& c : name)
    if (c == '/') c = '_';
  return name;
}

// The comment that says how the scene was made and what the plan held.
std::string provenance(const SceneImportOptions& o, const std::string& plan_path, const FloorPlan& plan,
                       const ImportedScene& s, bool r2v) {
  std::string cmd = "# aif scene import --format " + o.format + " --seed " + std::to_string(o.seed) +
                    " --min-path " + format_double(o.min_path) + " --wall-thickness " + format_double(o.wall_thickness);
  if (r2v) {
    cmd += o.px_per_m > 0.0 ? " --px-per-m " + format_double(o.px_per_m) : " --door-width " + format_double(o.door_width);
    cmd += " --narrow-doors " + o.narrow_doors;
  } else {
    cmd += " --step " + format_double(o.step);
  }
  if (!o.common.config_path.empty()) cmd += " --config " + o.common.config_path;
  for (const std::string& a : o.common.overrides) cmd += " --set " + a;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "# boxes: walls %d, furniture %d; doors cut %d, narrower than the robot and shut %d; "
                "slanted edges %d; home to object %.3f m by the oracle, in a free region of %.2f m^2\n",
                s.walls, s.furniture, plan.doors, plan.narrow_doors_closed, plan.slanted_edges,
                s.path_length, s.free_area);
  return cmd + " " + plan_path + "\n" + buf;
}

}  // namespace

Action register_scene_import(CLI::App& scene) {
  auto o = std::make_shared<SceneImportOptions>();
  CLI::App* cmd = scene.add_subcommand(
      "import", "turn real floor plans (HouseExpo JSON, R2V annotations) into scenes: walls and furniture as "
                "boxes, home and object placed by --seed a path apart");
  cmd->add_option("--format", o->format, "the plans' format: houseexpo (JSON in metres) or r2v (text in pixels)")
      ->required()->check(CLI::IsMember({"houseexpo", "r2v"}));
  cmd->add_option("plans", o->input, "a plan file, or a folder of them (*.json, *.txt; subfolders too)")->required();
  cmd->add_option("--out", o->out, "the scene file (one plan) or the folder of scene files (a folder of plans)")
      ->required();
  add_seed_option(*cmd, o->seed, "placement seed: the same seed and plan always give the same scene");
  cmd->add_option("--min-path", o->min_path, "the oracle's path from home to the object at least this long (m)")
      ->capture_default_str()->check(number_in(0.0, 1000.0));
  CLI::Option* ppm = cmd->add_option("--px-per-m", o->px_per_m, "r2v: pixels per metre (else from --door-width)")
                         ->check(number_in(0.0, 1e6, true));
  CLI::Option* door = cmd->add_option("--door-width", o->door_width,
                                      "r2v: the median door is this wide, which gives the scale (m)")
                          ->capture_default_str()->check(number_in(0.1, 10.0));
  ppm->excludes(door);
  cmd->add_option("--wall-thickness", o->wall_thickness,
                  "r2v walls, houseexpo walls drawn with no thickness, and the room's own walls (m)")
      ->capture_default_str()->check(number_in(0.01, 1.0));
  cmd->add_option("--step", o->step, "houseexpo: slanted walls become staircases of steps at most this long (m)")
      ->capture_default_str()->check(number_in(0.01, 10.0));
  cmd->add_option("--narrow-doors", o->narrow_doors,
                  "r2v: a door narrower than the robot is left shut (close) or refuses the plan (refuse)")
      ->capture_default_str()->check(CLI::IsMember({"close", "refuse"}));
  cmd->add_flag("--skip-refused", o->skip_refused,
                "importing a folder: a plan that cannot be imported is skipped with a warning, not an error");
  add_config_options(*cmd, o->common);
  return [o, cmd, ppm, door]() -> int {
    if (!cmd->parsed()) return -1;
    const Config config = resolve_config(o->common);
    const bool r2v = o->format == "r2v";
    if (!r2v && (ppm->count() > 0 || door->count() > 0))
      throw InputError(std::string(ppm->count() > 0 ? "--px-per-m" : "--door-width") +
                       ": houseexpo plans are in metres; the scale options are for r2v");
    FloorPlanOptions options;
    options.px_per_m = o->px_per_m;
    options.door_width = o->door_width;
    options.wall_thickness = o->wall_thickness;
    options.step = o->step;
    options.robot_diameter = 2.0 * config.robot.radius;
    options.narrow_doors = o->narrow_doors == "refuse" ? NarrowDoors::kRefuse : NarrowDoors::kClose;
    PlacementOptions placement;
    placement.seed = o->seed;
    placement.min_path = o->min_path;
    placement.clearance = config.random_scene.clearance;
    const FloorPlanFormat format = r2v ? FloorPlanFormat::kR2V : FloorPlanFormat::kHouseExpo;
    const auto import_one = [&](const std::string& path) {
      const FloorPlan plan = read_floorplan(format, read_file(path), path, options);
      const ImportedScene s = floorplan_to_scene(plan, config, options, placement, path);
      return provenance(*o, path, plan, s, r2v) + scene_to_yaml(s.scene);
    };

    std::error_code ec;
    if (!fs::is_directory(o->input, ec)) {
      check_output_name(o->out, "--out", ".yaml", "scene YAML");
      const std::string text = import_one(o->input);
      ensure_parent_folder(o->out, "--out");
      AtomicFile f(o->out);
      f.write(text);
      f.commit();
      std::printf("%s: imported into %s\n", printable(o->input).c_str(), printable(o->out).c_str());
      return 0;
    }

    StagedFolder::check(o->out, "--out", kSceneFolder);
    std::vector<fs::path> plans;
    find_plans(o->input, r2v ? ".txt" : ".json", plans);
    if (plans.empty())
      throw InputError(o->input + ": no " + (r2v ? "*.txt" : "*.json") + " plans in the folder or below it");
    std::map<std::string, std::string> scenes;  // file name -> text
    int refused = 0;
    for (const fs::path& p : plans) {
      const std::string name = scene_name(p, o->input);
      if (scenes.count(name) > 0)
        throw InputError(p.string() + ": its scene name " + name + " is another plan's too (rename one)");
      try {
        scenes[name] = import_one(p.string());
      } catch (const InputError& e) {
        if (!o->skip_refused) throw;
        std::fprintf(stderr, "aif: warning: %s\n", e.what());
        ++refused;
      }
    }
    if (scenes.empty()) throw InputError(o->input + ": every plan was refused; nothing to write");
    StagedFolder folder(o->out, "--out", kSceneFolder);
    try {
      for (const auto& [name, text] : scenes) {
        AtomicFile f(folder.path() + "/" + name);
        f.write(text);
        f.commit();
      }
    } catch (const IoError& e) {
      throw IoError(folder.as_target(e.what()));
    } catch (const InputError& e) {
      throw InputError(folder.as_target(e.what()));
    }
    folder.commit();
    std::printf("%s: imported %zu plans into %s (%d refused)\n", o->input.c_str(), scenes.size(), o->out.c_str(),
                refused);
    return 0;
  };
}

}  // namespace aif::cli
