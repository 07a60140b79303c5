// 8-bit RGB/RGBA images, top row first, and their PNG files (libpng).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aif::render {

struct Image {
  int width = 0, height = 0, channels = 0;  // channels 3 (RGB) or 4 (RGBA)
  std::vector<uint8_t> pixels;              // width * height * channels, top row first

  const uint8_t* at(int x, int y) const {
    return &pixels[(static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) *
                   static_cast<size_t>(channels)];
  }
};

// Drops the alpha channel: `rgb` becomes rgba.size() / 4 pixels of 3 bytes (same order).
void rgba_to_rgb(const std::vector<uint8_t>& rgba, std::vector<uint8_t>& rgb);
// The same for `pixels` pixels at raw pointers (rows of a larger buffer, say).
void rgba_to_rgb(const uint8_t* rgba, size_t pixels, uint8_t* rgb);

// Writes `path` directly (`compression` 0-9; frames use a fast 1). Throws std::runtime_error.
void write_png(const std::string& path, const Image& image, int compression = 6);
// Writes `path` through a temporary file renamed when complete.
void write_png_atomic(const std::string& path, const Image& image, int compression = 6);
// Reads any 8-bit PNG as RGB or RGBA (palette and grey expanded). Throws std::runtime_error.
Image read_png(const std::string& path);

}  // namespace aif::render
