// Frame cost of the offscreen renderer (EGL; Mesa's llvmpipe on the project's machines): the
// 3D view alone, with the panel, and with the read-back `aif render` does for every frame. The
// episode is advanced one control step per frame, as in the video.
#include <benchmark/benchmark.h>

#include <time.h>

#include <memory>
#include <stdexcept>
#include <vector>

#include "aif/render/camera.hpp"
#include "aif/render/offscreen.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/playback.hpp"
#include "aif/render/renderer.hpp"

namespace {

using namespace aif;

struct Gl {
  std::unique_ptr<render::EglContext> egl;
  Gl() {
    try {
      egl = std::make_unique<render::EglContext>();
    } catch (const std::exception&) {
    }
  }
};
Gl& gl() {
  static Gl g;
  return g;
}

// range(0) x range(1): frame size; range(2): 0 view only, 1 + panel, 2 + panel + read-back;
// range(3): MSAA samples.
void BM_RenderFrame(benchmark::State& state) {
  if (!gl().egl) {
    state.SkipWithError("no EGL context");
    return;
  }
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const int mode = static_cast<int>(state.range(2)), samples = static_cast<int>(state.range(3));
  Config config;
  const Scene scene = default_scene();
  render::Framebuffer fb(w, h, samples);
  render::Renderer renderer(config, scene);
  std::unique_ptr<render::OffscreenImGui> imgui;
  if (mode >= 1) imgui = std::make_unique<render::OffscreenImGui>();
  render::Playback play(config, scene, 3);
  render::CameraRig camera(scene.width, scene.height);
  const render::Viewport vp = render::scene_viewport(w, h, mode >= 1);
  std::vector<uint8_t> rgb;
  render::Overlays overlays;
  auto process_cpu = [] {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  };
  const double cpu0 = process_cpu();
  for (auto _ : state) {
    if (!play.step()) play.restart(play.seed());
    camera.update(play.episode().plant_state().pose(), 1.0 / 30.0);
    fb.bind();
    renderer.draw(play.frame(), overlays, camera.matrices(vp), vp);
    if (imgui) {
      imgui->new_frame(w, h, 1.0 / 30.0);
      render::draw_panel({play.episode(), play.history(), play.seed()}, w, h, nullptr);
      imgui->render();
    }
    // Without the read-back, finish the frame so its raster work is counted.
    if (mode >= 2)
      fb.read_rgb(rgb);
    else
      fb.read_rgba(rgb);
    benchmark::DoNotOptimize(rgb.data());
  }
  // CPU of every thread of the process (llvmpipe rasterises on its own threads) per frame.
  state.counters["cpu_ms"] = 1000.0 * (process_cpu() - cpu0) / static_cast<double>(state.iterations());
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_RenderFrame)
    ->ArgNames({"w", "h", "mode", "msaa"})
    ->Args({960, 540, 0, 0})
    ->Args({960, 540, 1, 0})
    ->Args({960, 540, 2, 0})
    ->Args({960, 540, 2, 4})
    ->Args({1280, 720, 2, 0})
    ->Args({1280, 720, 2, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
