// aif render: one episode rendered offscreen (EGL, no display), one frame per control step at
// 30 fps, with the viewer's renderer and panel, encoded by ffmpeg or written as PNG frames.
// Everything the command line can get wrong (sizes, names, ffmpeg missing, an output folder
// that cannot be made or written) is checked before the EGL context and the calibration.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/render/camera.hpp"
#include "aif/render/frame_folder.hpp"
#include "aif/render/image_io.hpp"
#include "aif/render/offscreen.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/playback.hpp"
#include "aif/render/renderer.hpp"
#include "aif/render/video.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "progress.hpp"

namespace aif::cli {

namespace {

using Clock = std::chrono::steady_clock;

struct RenderOptions {
  CommonOptions common;
  std::string out;
  std::string frames_dir;
  int width = 960;  // keeps up with real time on llvmpipe (2 cores)
  int height = 540;
  std::string camera = "follow";
  std::string map = "none";
  std::string overlays = render::kDefaultOverlays;
  std::string max_steps;  // --max-steps as typed ("" without)
  int max_frames = -1;  // with frames_given: at least 1
  bool frames_given = false;
  double hold_s = 1.0;
  int samples = 0;
  bool no_panel = false;
  bool no_calibrate = false;
  bool quiet = false;
};

// --frames-dir DIR: its parent can hold DIR and DIR's temporary sibling; DIR, if there, is a
// writable folder (DIR itself is made only when the frames are complete).
void check_frames_dir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::string bare = dir;
  while (bare.size() > 1 && bare.back() == '/') bare.pop_back();
  ensure_parent_folder(bare, "--frames-dir");
  std::error_code ec;
  if (fs::exists(bare, ec) && !fs::is_directory(bare, ec))
    throw InputError("--frames-dir " + dir + ": exists and is not a folder");
  if (fs::is_directory(bare, ec) && ::access(bare.c_str(), W_OK) != 0)
    throw InputError("--frames-dir " + dir + ": the folder is not writable");
}

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// "frame 120, step 119 of at most 3000, 29.5 fps, 4.1 s" (on a terminal, redrawn in place).
void show_progress(ProgressLine& line, int frames, const Episode& e, double elapsed_s, bool final) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "frame %d, step %d of at most %d, %.1f fps, %.1f s", frames, e.steps_taken(),
                e.config().task.max_steps, elapsed_s > 0.0 ? frames / elapsed_s : 0.0, elapsed_s);
  line.update(buf, final);
}

int render_episode(const RenderOptions& o) {
  if (o.out.empty() && o.frames_dir.empty())
    throw InputError("render: give --out FILE.mp4 and/or --frames-dir DIR");
  if (!o.out.empty()) check_output_name(o.out, "--out", ".mp4", "MP4 video");
  const std::string size = "--width " + std::to_string(o.width) + " --height " + std::to_string(o.height);
  if (!o.out.empty() && (o.width % 2 || o.height % 2))
    throw InputError(size + ": the video (--out) needs even sizes");
  const auto camera_mode = render::parse_camera_mode(o.camera);
  if (!camera_mode) throw InputError("--camera " + o.camera + ": expected follow, orbit or top");
  const auto parsed_overlays = render::parse_overlays(o.overlays);
  if (!parsed_overlays)
    throw InputError("--overlays " + o.overlays +
                     ": expected a comma-separated list of rays, rollouts and trail, or none");
  render::Overlays overlays = *parsed_overlays;
  const auto map = render::parse_floor_map(o.map);
  if (!map) throw InputError("--map " + o.map + ": expected " + render::kFloorMapChoices);
  overlays.map = *map;

  Config config = resolve_config(o.common, [&](Config& c) { apply_max_steps(o.max_steps, c); });
  if (o.no_calibrate) config.calibration.enabled = false;
  const Scene scene = resolve_scene(o.common, config);
  if (overlays.map == render::FloorMap::kObject && config.task.object_known)
    throw InputError("--map object: the belief over the object's place is kept only with task.object_known: false (--set task.object_known=false)");
  if (!o.out.empty()) {
    if (render::find_ffmpeg().empty())
      throw InputError("--out " + o.out + ": ffmpeg is missing, it encodes the video (Debian package ffmpeg)");
    ensure_parent_folder(o.out, "--out");
    check_output_file(o.out, "--out " + o.out);  // before the episode: a device or a mount point is refused
  }
  if (!o.frames_dir.empty()) check_frames_dir(o.frames_dir);

  try {
    render::EglContext egl;
    std::unique_ptr<render::FrameFolder> frame_folder;
    if (!o.frames_dir.empty()) frame_folder = std::make_unique<render::FrameFolder>(o.frames_dir);
    render::Framebuffer fb(o.width, o.height, o.samples);
    render::Renderer renderer(config, scene);
    std::unique_ptr<render::OffscreenImGui> imgui;
    if (!o.no_panel) imgui = std::make_unique<render::OffscreenImGui>();
    render::Playback play(config, scene, o.common.seed);
    render::CameraRig camera(scene.width, scene.height);
    camera.mode = *camera_mode;
    camera.reset_follow(play.episode().plant_state().pose());

    constexpr int kFps = 30;
    const double frame_dt = 1.0 / kFps;
    std::unique_ptr<render::VideoEncoder> video;
    if (!o.out.empty()) video = std::make_unique<render::VideoEncoder>(o.out, o.width, o.height, kFps);

    const render::Viewport vp = render::scene_viewport(o.width, o.height, !o.no_panel);
    std::vector<uint8_t> rgb;
    render::Image png;
    int frames = 0, hold = 0;
    const int hold_frames = static_cast<int>(o.hold_s * kFps + 0.5);
    Clock::duration t_step{}, t_draw{}, t_read{}, t_out{};
    ProgressLine line("aif render", o.quiet);
    const auto t0 = Clock::now();
    for (;;) {
      if (o.frames_given && frames >= o.max_frames) break;
      // Frame k shows the world after k control steps; then the final state is held.
      auto a = Clock::now();
      if (frames > 0 && !play.step()) {
        if (hold >= hold_frames) break;
        ++hold;
      }
      auto b = Clock::now();
      t_step += b - a;
      camera.update(play.episode().plant_state().pose(), frame_dt);
      fb.bind();
      renderer.draw(play.frame(), overlays, camera.matrices(vp), vp);
      if (imgui) {
        imgui->new_frame(o.width, o.height, frame_dt);
        render::draw_panel({play.episode(), play.history(), play.seed()}, o.width, o.height, nullptr);
        imgui->render();
      }
      a = Clock::now();
      t_draw += a - b;
      fb.read_rgb(rgb);
      b = Clock::now();
      t_read += b - a;
      if (video) video->write_frame(rgb);
      if (frame_folder) {
        png.width = o.width;
        png.height = o.height;
        png.channels = 3;
        png.pixels = rgb;
        frame_folder->write(frames, png);
      }
      t_out += Clock::now() - b;
      ++frames;
      if (line.due()) show_progress(line, frames, play.episode(), seconds(Clock::now() - t0), false);
    }
    const std::string codec = video ? video->codec() : "";
    if (video) video->finish();
    if (frame_folder) frame_folder->commit();  // after the video: a failed one leaves no frames
    const double wall = seconds(Clock::now() - t0);
    show_progress(line, frames, play.episode(), wall, true);
    // What was written, in one line (--quiet prints this alone).
    std::string wrote = video ? o.out : "";
    if (!o.frames_dir.empty())
      wrote += (wrote.empty() ? "" : " and ") + std::to_string(frames) + " frames to " + o.frames_dir +
               (o.frames_dir.back() == '/' ? "" : "/");
    if (!o.quiet) {
      const auto ms = [&](Clock::duration d) { return frames ? 1000.0 * seconds(d) / frames : 0.0; };
      const EpisodeSummary s = play.episode().summary();
      std::printf("%s after %d steps; %d frames at %dx%d (%s) in %.2f s: %.1f fps, %.2fx real time\n",
                  s.reason().c_str(), s.steps, frames, o.width, o.height,
                  video ? codec.c_str() : "png", wall, wall > 0 ? frames / wall : 0.0,
                  wall > 0 ? frames / wall / kFps : 0.0);
      std::printf("  %s\n", egl.description().c_str());
      std::printf("  per frame: step %.2f ms, draw %.2f ms, read %.2f ms, %s %.2f ms\n", ms(t_step),
                  ms(t_draw), ms(t_read), video ? "encode pipe" : "png", ms(t_out));
      std::printf("  wrote %s\n", printable(wrote).c_str());
    } else {
      std::printf("wrote %s\n", printable(wrote).c_str());
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

Action register_render(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "render one episode offscreen (EGL) to an mp4 through ffmpeg, or to PNG frames");
  add_config_options(*cmd, o->common);
  add_scene_options(*cmd, o->common);
  cmd->add_option("--out", o->out, "video file (.mp4), one frame per control step at 30 fps");
  cmd->add_option("--frames-dir", o->frames_dir, "write PNG frames frame_00000.png ... here");
  cmd->add_option("--width", o->width, "frame width (px)")->capture_default_str()->check(integer_in(64, 7680));
  cmd->add_option("--height", o->height, "frame height (px)")->capture_default_str()->check(integer_in(64, 4320));
  cmd->add_option("--camera", o->camera, "follow | orbit | top")->capture_default_str();
  cmd->add_option("--map", o->map, "belief map on the floor: none | occupancy | uncertainty | visits | object (the object search's belief)")
      ->capture_default_str();
  cmd->add_option("--overlays", o->overlays,
                  "comma-separated: rays (with hit points), rollouts (the candidates), trail; or none")
      ->capture_default_str();
  add_max_steps_option(*cmd, o->max_steps);
  CLI::Option* frames = cmd->add_option("--frames", o->max_frames, "stop after this many frames (at least 1)")
                            ->check(integer_in(1, std::numeric_limits<int>::max()));
  cmd->add_option("--hold", o->hold_s, "seconds the final state is held at the end")
      ->check(number_in(0.0, 60.0))
      ->capture_default_str();
  cmd->add_option("--samples", o->samples, "multisample anti-aliasing samples (0 = off)")
      ->check(integer_in(0, 8))
      ->capture_default_str();
  cmd->add_flag("--no-panel", o->no_panel, "the 3D view only, without the side panel");
  cmd->add_flag("--no-calibrate", o->no_calibrate, "skip the calibration phase (sec 7.2)");
  cmd->add_flag("--quiet", o->quiet, "no progress and no summary: only the line naming what was written");
  return [o, frames] {
    o->frames_given = frames->count() > 0;
    return render_episode(*o);
  };
}

}  // namespace aif::cli
