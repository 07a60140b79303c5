// Importing floor plans (aif scene import): one plan read, turned into a scene (home and object
// placed by the oracle, the scene validated) and printed as YAML, as the command does for each
// file. The plans are made here, each the size of a dataset's typical home: items_per_second is
// plans a second.
#include <benchmark/benchmark.h>

#include <string>

#include "aif/config.hpp"
#include "aif/floorplan.hpp"
#include "aif/scene_io.hpp"

namespace aif {
namespace {

// An R2V plan at 50 px/m: a grid of rooms 4 m x 3.6 m (nx x ny), each inner wall drawn in one
// piece per room side with a 0.9 m door in it, the outer walls split at every junction, a box of
// furniture in every room.
std::string r2v_plan(int nx, int ny) {
  const int w = 200, h = 180;  // room size (px)
  std::string t;
  const auto line = [&](int x1, int y1, int x2, int y2, const char* c) {
    t += std::to_string(x1) + "\t" + std::to_string(y1) + "\t" + std::to_string(x2) + "\t" + std::to_string(y2) +
         "\t" + c + "\t1\t1\n";
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      const int x = i * w, y = j * h;
      line(x, y, x + w, y, "wall");  // top side
      line(x, y, x, y + h, "wall");  // left side
      if (j > 0) line(x + 60, y, x + 105, y, "door");
      if (i > 0) line(x, y + 70, x, y + 115, "door");
      line(x + 20, y + 20, x + 70, y + 50, i % 2 == 0 ? "bathtub" : "cooking_counter");
      line(x + 120, y + 120, x + 140, y + 140, "bedroom");
    }
  line(0, ny * h, nx * w, ny * h, "wall");
  line(nx * w, 0, nx * w, ny * h, "wall");
  return t;
}

// A HouseExpo plan: a 12 x 9 m house with two inner walls (notches 0.1 m thick from the bottom,
// doorways above them), a corner cut away, and a slanted corner (a staircase).
const char* kHouseExpoPlan =
    "{\"id\": \"bench\", \"room_num\": 3, \"bbox\": {\"min\": [0, 0], \"max\": [12, 9]}, \"verts\": "
    "[[0, 0], [3.95, 0], [3.95, 5], [4.05, 5], [4.05, 0], [7.95, 0], [7.95, 5], [8.05, 5], [8.05, 0], "
    "[12, 0], [12, 6], [10, 6], [10, 9], [1, 9], [0, 8]], "
    "\"room_category\": {\"bedroom\": [[0, 0, 3.95, 5]], \"kitchen\": [[4.05, 0, 7.95, 5]]}}";

void import_loop(benchmark::State& state, FloorPlanFormat format, const std::string& text,
                 const FloorPlanOptions& options) {
  const Config config;
  PlacementOptions placement;
  uint64_t seed = 0;
  size_t boxes = 0;
  for (auto _ : state) {
    placement.seed = seed++;
    const FloorPlan plan = read_floorplan(format, text, "bench", options);
    const ImportedScene s = floorplan_to_scene(plan, config, options, placement, "bench");
    const std::string yaml = scene_to_yaml(s.scene);
    benchmark::DoNotOptimize(yaml.data());
    boxes = s.scene.obstacles.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["boxes"] = static_cast<double>(boxes);
}

// Arg: rooms along each side (3: a 12 x 10.8 m flat of 9 rooms).
void BM_ImportR2V(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  FloorPlanOptions o;
  o.px_per_m = 50.0;
  import_loop(state, FloorPlanFormat::kR2V, r2v_plan(n, n), o);
}
BENCHMARK(BM_ImportR2V)->Arg(2)->Arg(3)->Arg(5)->Unit(benchmark::kMillisecond);

void BM_ImportHouseExpo(benchmark::State& state) {
  import_loop(state, FloorPlanFormat::kHouseExpo, kHouseExpoPlan, FloorPlanOptions{});
}
BENCHMARK(BM_ImportHouseExpo)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aif
