// Offscreen OpenGL 3.3 core through EGL, without any display server: Mesa's surfaceless
// platform first, then the default display with a 1x1 pbuffer. Frames are drawn into a
// framebuffer object (optionally multisampled, resolved before reading) and read back as
// top-row-first RGB or RGBA.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aif::render {

class EglContext {
 public:
  // Throws std::runtime_error saying what failed (no EGL display, no GL 3.3 core, ...).
  EglContext();
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // "EGL 1.5 surfaceless, llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa ..."
  const std::string& description() const { return description_; }

  struct Impl;  // EGL handles (public for the implementation's helpers)

 private:
  std::unique_ptr<Impl> impl_;
  std::string description_;
};

// A colour + depth render target of a fixed size in the current context.
class Framebuffer {
 public:
  // Throws std::runtime_error when the driver cannot complete it (nothing leaks then).
  Framebuffer(int width, int height, int samples);
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  void bind();  // as the draw target, viewport = whole frame
  // Resolves (if multisampled) and reads the frame, top row first, 3 or 4 bytes per pixel.
  void read_rgb(std::vector<uint8_t>& out);
  void read_rgba(std::vector<uint8_t>& out);

 private:
  void resolve_and_bind_for_read();
  int width_, height_, samples_;
  struct Targets;  // the GL names, each freeing itself (also when the constructor throws)
  std::unique_ptr<Targets> gl_;
  std::vector<uint8_t> scratch_;
};

// Reads the currently bound read framebuffer (e.g. a window's back buffer), top row first.
void read_pixels_rgba(int width, int height, std::vector<uint8_t>& out);

}  // namespace aif::render
