// aif.Renderer: frames of an aif.Episode from the renderer of `aif render` (aifrender: EGL,
// offscreen, no display), as (height, width, 3) uint8 NumPy arrays. Built only with the
// renderer (AIF_BUILD_RENDER).
//
// One EGL context serves every Renderer of the process: Mesa's eglTerminate ends every context
// of a display, so one renderer per context would break the others when it is collected. It is
// made current for each call (draw, read, destruction) and released after, so any thread may
// render; all of it runs with the GIL held, which orders the calls.
#include <EGL/egl.h>
#include <imgui.h>

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "aif/render/camera.hpp"
#include "aif/render/history.hpp"
#include "aif/render/offscreen.hpp"
#include "aif/render/panel.hpp"
#include "aif/render/renderer.hpp"
#include "bindings.hpp"

namespace aif::py_bindings {

namespace {

// The process's EGL context (and the ImGui of the panel, made on first use), shared by the
// renderers alive; made again after the last one has gone.
struct SharedGl {
  render::EglContext egl;  // current on this thread right after construction
  EGLDisplay display = eglGetCurrentDisplay();
  EGLSurface surface = eglGetCurrentSurface(EGL_DRAW);
  EGLContext context = eglGetCurrentContext();
  std::unique_ptr<render::OffscreenImGui> imgui;

  SharedGl() { release(); }
  ~SharedGl() {
    if (imgui) {
      make_current();
      imgui.reset();
    }
  }
  void make_current() {
    if (!eglMakeCurrent(display, surface, surface, context))
      throw std::runtime_error("aif.Renderer: the EGL context cannot be made current on this thread");
  }
  void release() { eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

  static std::shared_ptr<SharedGl> get() {
    static std::weak_ptr<SharedGl> shared;
    std::shared_ptr<SharedGl> gl = shared.lock();
    if (!gl) {
      gl = std::make_shared<SharedGl>();
      shared = gl;
    }
    return gl;
  }
};

// The context current for one call, released at its end (also when the call throws).
class Current {
 public:
  explicit Current(SharedGl& gl) : gl_(gl) { gl_.make_current(); }
  ~Current() { gl_.release(); }
  Current(const Current&) = delete;
  Current& operator=(const Current&) = delete;

 private:
  SharedGl& gl_;
};

const char* const kSizeError = "expected an integer in [64, 7680] for width, [64, 4320] for height";

class RendererHandle {
 public:
  RendererHandle(py::object episode, int width, int height, const std::string& camera,
                 const std::string& overlays, const std::string& map, bool panel, int samples,
                 long slot)
      : width_(width), height_(height), panel_(panel), slot_(slot) {
    if (width < 64 || width > 7680 || height < 64 || height > 4320)
      throw InputError("Renderer: width " + std::to_string(width) + ", height " +
                       std::to_string(height) + ": " + kSizeError);
    if (samples < 0 || samples > 8)
      throw InputError("Renderer: samples " + std::to_string(samples) + ": expected an integer in [0, 8]");
    const auto mode = render::parse_camera_mode(camera);
    if (!mode) throw InputError("Renderer: camera \"" + camera + "\": expected follow, orbit or top");
    const auto parsed = render::parse_overlays(overlays);
    if (!parsed)
      throw InputError("Renderer: overlays \"" + overlays +
                       "\": expected a comma-separated list of rays, rollouts and trail, or none");
    overlays_ = *parsed;
    const auto floor = render::parse_floor_map(map);
    if (!floor)
      throw InputError("Renderer: map \"" + map + "\": expected " + render::kFloorMapChoices);
    overlays_.map = *floor;
    camera_mode_ = *mode;

    if (slot_ >= 0) episode_ = episode;  // an aif.EpisodeBatch and one of its slots
    const Episode& e = source(episode, "Renderer");
    if (overlays_.map == render::FloorMap::kObject && e.config().task.object_known)
      throw InputError("Renderer: map \"object\": the belief over the object's place is kept only with "
                       "task.object_known: false");
    gl_ = SharedGl::get();
    const Current current(*gl_);
    if (panel_ && !gl_->imgui) gl_->imgui = std::make_unique<render::OffscreenImGui>();
    framebuffer_ = std::make_unique<render::Framebuffer>(width, height, samples);
    attach(std::move(episode), e);
  }

  ~RendererHandle() {
    if (!gl_) return;
    try {
      const Current current(*gl_);
      renderer_.reset();
      framebuffer_.reset();
    } catch (const std::exception&) {
      // The context cannot be made current here (another thread holds it): the GL objects
      // go with the context when the last renderer has gone.
      (void)renderer_.release();
      (void)framebuffer_.release();
    }
  }
  RendererHandle(const RendererHandle&) = delete;
  RendererHandle& operator=(const RendererHandle&) = delete;

  // Follows `episode` from now on.
  void reset(py::object episode) {
    if (slot_ >= 0) throw std::runtime_error("aif.Renderer.reset: this renderer follows a slot of a batch");
    const Episode& e = read_episode(episode, "Renderer.reset");
    const Current current(*gl_);
    attach(std::move(episode), e);
  }

  // After each step of the episode: its record, for the trail and the panel's plots.
  void record(const StepRecord& r) {
    history_.record(r, source(episode_, "Renderer.record"));
  }

  py::array render() {
    const Episode& e = source(episode_, "Renderer.render");
    // The slot started its next episode (its seed is another: next_episode_seed).
    if (slot_ >= 0 && (e.seed() != seed_ || e.steps_taken() < last_frame_step_)) {
      const Current current(*gl_);
      attach(episode_, e);
    }
    // The follow camera eases behind the robot in simulated time: one control step per step
    // taken since the last frame (nothing when rendered twice without a step).
    const int steps = e.steps_taken();
    camera_->update(e.plant_state().pose(), (steps - last_frame_step_) * e.config().world.dt);
    last_frame_step_ = steps;
    const render::Viewport vp = render::scene_viewport(width_, height_, panel_);
    {
      const Current current(*gl_);
      framebuffer_->bind();
      renderer_->draw(render::FrameInput{e, history_, render::capture_bodies(e)}, overlays_,
                      camera_->matrices(vp), vp);
      if (panel_) draw_panel(e);
      framebuffer_->read_rgb(pixels_);
    }
    py::array_t<uint8_t> out({static_cast<py::ssize_t>(height_), static_cast<py::ssize_t>(width_),
                              static_cast<py::ssize_t>(3)});
    std::copy(pixels_.begin(), pixels_.end(), out.mutable_data());
    return out;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  py::object episode() const { return episode_; }
  std::string description() const { return gl_->egl.description(); }

 private:
  // With the context current: the panel over the bound framebuffer. ImGui lays a window out
  // from what it measured the frame before (a window just made is hidden for that frame, the
  // scroll bar follows the last content height), so the panel is laid out once without drawing
  // and then drawn: each frame shows the episode as it is, whatever was rendered before.
  void draw_panel(const Episode& e) {
    const double dt = e.config().world.dt;
    gl_->imgui->new_frame(width_, height_, dt);
    render::draw_panel({e, history_, seed_}, width_, height_, nullptr);
    ImGui::EndFrame();
    gl_->imgui->new_frame(width_, height_, dt);
    render::draw_panel({e, history_, seed_}, width_, height_, nullptr);
    gl_->imgui->render();
  }

  // The episode followed: the aif.Episode `owner`, or slot_ of the aif.EpisodeBatch `owner`.
  const Episode& source(const py::handle& owner, const char* what) const {
    return slot_ < 0 ? read_episode(owner, what)
                     : read_batch_episode(owner, static_cast<size_t>(slot_), what);
  }

  // With the context current: the room's meshes of the episode's scene, a fresh history and
  // camera.
  void attach(py::object episode, const Episode& e) {
    renderer_.reset();
    renderer_ = std::make_unique<render::Renderer>(e.config(), e.scene());
    episode_ = std::move(episode);
    seed_ = e.seed();
    history_.reset(e);
    camera_ = std::make_unique<render::CameraRig>(e.scene().width, e.scene().height);
    camera_->mode = camera_mode_;
    camera_->reset_follow(e.plant_state().pose());
    last_frame_step_ = e.steps_taken();
  }

  int width_, height_;
  bool panel_;
  render::Overlays overlays_;
  render::CameraMode camera_mode_ = render::CameraMode::kFollow;
  std::shared_ptr<SharedGl> gl_;
  std::unique_ptr<render::Framebuffer> framebuffer_;
  std::unique_ptr<render::Renderer> renderer_;
  py::object episode_;
  long slot_ = -1;                     // >= 0: episode_ is an aif.EpisodeBatch, this its slot
  uint64_t seed_ = 0;
  render::History history_;
  std::unique_ptr<render::CameraRig> camera_;
  int last_frame_step_ = 0;
  std::vector<uint8_t> pixels_;
};

}  // namespace

void bind_render(py::module_& m) {
  py::class_<RendererHandle>(m, "Renderer", R"doc(
Frames of an episode from the renderer of `aif render` (OpenGL 3.3 through EGL, offscreen, no
display needed): the room, the robot, the object and the overlays, optionally with the panel.

    ep = aif.Episode(aif.Config(), aif.Scene.default(), seed=3)
    r = aif.Renderer(ep, width=640, height=480)     # camera follow | orbit | top
    rec = ep.step(); r.record(rec)                  # after each step: the trail and the panel
    frame = r.render()                              # (480, 640, 3) uint8, the episode as it is

aif.Renderer(batch, slot=i) follows slot i of an aif.EpisodeBatch (aif.vector's render()).
reset(episode) follows another episode (any config and scene). Bad sizes or names raise
ValueError; no EGL / OpenGL 3.3 context raises RuntimeError.)doc")
      .def(py::init<py::object, int, int, const std::string&, const std::string&, const std::string&,
                    bool, int, long>(),
           py::arg("episode"), py::arg("width") = 640, py::arg("height") = 480,
           py::arg("camera") = "follow", py::arg("overlays") = render::kDefaultOverlays,
           py::arg("map") = "none", py::arg("panel") = false, py::arg("samples") = 0,
           py::arg("slot") = -1,
           "episode: an aif.Episode, or an aif.EpisodeBatch with slot: the batch's episode in that "
           "slot, followed across its restarts (no trail: the batch keeps no records)")
      .def("reset", &RendererHandle::reset, py::arg("episode"),
           "Follows `episode` from its current state; the trail starts afresh.")
      .def("record", &RendererHandle::record, py::arg("record"),
           "After each step: the StepRecord it returned (the trail, the panel's plots).")
      .def("render", &RendererHandle::render,
           "The episode as it is now: a new (height, width, 3) uint8 array, top row first.")
      .def_property_readonly("width", &RendererHandle::width)
      .def_property_readonly("height", &RendererHandle::height)
      .def_property_readonly("episode", &RendererHandle::episode)
      .def_property_readonly("description", &RendererHandle::description,
                             "The EGL platform and OpenGL renderer, e.g. llvmpipe.");
}

}  // namespace aif::py_bindings
