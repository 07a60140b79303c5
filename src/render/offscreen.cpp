#include "aif/render/offscreen.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstring>
#include <stdexcept>
#include <string>

#include "aif/render/image_io.hpp"
#include "render/gl.hpp"
#include "render/gl_name.hpp"

namespace aif::render {

struct EglContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
};

namespace {

bool has_extension(const char* list, const char* name) {
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

// Tries one display: initialise, pick a config, make a 3.3 core context current (surfaceless
// when the display supports it, else on a 1x1 pbuffer). Leaves `impl` empty on failure.
bool try_display(EglContext::Impl& impl, EGLDisplay display, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = "no display";
    return false;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    why = "eglInitialize failed";
    return false;
  }
  const char* ext = eglQueryString(display, EGL_EXTENSIONS);
  const bool surfaceless = has_extension(ext, "EGL_KHR_surfaceless_context");
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, surfaceless ? 0 : EGL_PBUFFER_BIT,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count < 1) {
    why = "no RGB8/depth24 OpenGL config";
    eglTerminate(display);
    return false;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = "eglBindAPI(OpenGL) failed";
    eglTerminate(display);
    return false;
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    why = "no OpenGL 3.3 core context";
    eglTerminate(display);
    return false;
  }
  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
    if (surface == EGL_NO_SURFACE) {
      why = "no pbuffer surface";
      eglDestroyContext(display, context);
      eglTerminate(display);
      return false;
    }
  }
  if (!eglMakeCurrent(display, surface, surface, context)) {
    why = "eglMakeCurrent failed";
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    eglDestroyContext(display, context);
    eglTerminate(display);
    return false;
  }
  impl.display = display;
  impl.context = context;
  impl.surface = surface;
  return true;
}

}  // namespace

EglContext::EglContext() : impl_(std::make_unique<Impl>()) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::string why_surfaceless = "EGL_MESA_platform_surfaceless missing", why_default;
  bool ok = false;
  const char* platform = "";
  if (get_platform_display && has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
    ok = try_display(*impl_, get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
                     why_surfaceless);
    platform = "surfaceless";
  }
  if (!ok) {
    ok = try_display(*impl_, eglGetDisplay(EGL_DEFAULT_DISPLAY), why_default);
    platform = "default display";
  }
  if (!ok)
    throw std::runtime_error("EGL: no offscreen OpenGL 3.3 core context (surfaceless: " +
                             why_surfaceless + "; default display: " + why_default + ")");
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  description_ = std::string("EGL ") + platform + ", " + (renderer ? renderer : "?") + ", OpenGL " +
                 (version ? version : "?");
}

EglContext::~EglContext() {
  if (impl_->display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  if (impl_->surface != EGL_NO_SURFACE) eglDestroySurface(impl_->display, impl_->surface);
  eglDestroyContext(impl_->display, impl_->context);
  eglTerminate(impl_->display);
}

// One framebuffer object with a colour and (optionally) a depth renderbuffer.
struct Target {
  gl::FramebufferName fbo;
  gl::Renderbuffer color, depth;
};

struct Framebuffer::Targets {
  Target draw;     // multisampled when samples > 0
  Target resolve;  // single-sampled copy to read from (only when multisampled)
};

namespace {

void make_target(Target& t, int width, int height, int samples, bool with_depth) {
  auto storage = [&](GLenum format) {
    if (samples > 0)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  t.fbo = gl::FramebufferName::generate();
  glBindFramebuffer(GL_FRAMEBUFFER, t.fbo.get());
  t.color = gl::Renderbuffer::generate();
  glBindRenderbuffer(GL_RENDERBUFFER, t.color.get());
  storage(GL_RGBA8);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.color.get());
  if (with_depth) {
    t.depth = gl::Renderbuffer::generate();
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth.get());
    storage(GL_DEPTH_COMPONENT24);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth.get());
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    throw std::runtime_error("OpenGL: incomplete " + std::to_string(width) + "x" + std::to_string(height) +
                             " framebuffer");
  }
}

}  // namespace

Framebuffer::Framebuffer(int width, int height, int samples)
    : width_(width), height_(height), samples_(samples > 1 ? samples : 0),
      gl_(std::make_unique<Targets>()) {
  make_target(gl_->draw, width, height, samples_, true);
  if (samples_ > 0) make_target(gl_->resolve, width, height, 0, false);
  bind();
}

Framebuffer::~Framebuffer() = default;

void Framebuffer::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, gl_->draw.fbo.get());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve_and_bind_for_read() {
  if (samples_ > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->draw.fbo.get());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, gl_->resolve.fbo.get());
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->resolve.fbo.get());
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, gl_->draw.fbo.get());
  }
}

void read_pixels_rgba(int width, int height, std::vector<uint8_t>& out) {
  const size_t row = static_cast<size_t>(width) * 4;
  std::vector<uint8_t> tmp(row * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, tmp.data());
  out.resize(tmp.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(&out[static_cast<size_t>(y) * row], &tmp[static_cast<size_t>(height - 1 - y) * row], row);
}

void Framebuffer::read_rgba(std::vector<uint8_t>& out) {
  resolve_and_bind_for_read();
  read_pixels_rgba(width_, height_, out);
  bind();
}

void Framebuffer::read_rgb(std::vector<uint8_t>& out) {
  resolve_and_bind_for_read();
  const size_t w = static_cast<size_t>(width_), h = static_cast<size_t>(height_);
  scratch_.resize(w * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, scratch_.data());
  out.resize(w * h * 3);
  // Flip (GL's rows are bottom first) and drop alpha in one pass, row by row.
  for (size_t y = 0; y < h; ++y) rgba_to_rgb(&scratch_[(h - 1 - y) * w * 4], w, &out[y * w * 3]);
  bind();
}

}  // namespace aif::render
