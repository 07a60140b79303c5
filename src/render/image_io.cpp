#include "aif/render/image_io.hpp"

#include <png.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <system_error>

#include "aif/files.hpp"
#include "aif/temp_paths.hpp"

namespace aif::render {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

}  // namespace

void rgba_to_rgb(const uint8_t* rgba, size_t pixels, uint8_t* rgb) {
  for (size_t i = 0; i < pixels; ++i) {
    rgb[3 * i] = rgba[4 * i];
    rgb[3 * i + 1] = rgba[4 * i + 1];
    rgb[3 * i + 2] = rgba[4 * i + 2];
  }
}

void rgba_to_rgb(const std::vector<uint8_t>& rgba, std::vector<uint8_t>& rgb) {
  rgb.resize(rgba.size() / 4 * 3);
  rgba_to_rgb(rgba.data(), rgba.size() / 4, rgb.data());
}

void write_png(const std::string& path, const Image& img, int compression) {
  if (img.channels != 3 && img.channels != 4) throw std::runtime_error("write_png: 3 or 4 channels");
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) throw std::runtime_error(path + ": cannot open for writing");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("write_png: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error(path + ": PNG write failed");
  }
  png_init_io(png, f.get());
  png_set_compression_level(png, compression);
  if (compression <= 2) png_set_filter(png, 0, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height),
               8, img.channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const size_t stride = static_cast<size_t>(img.width) * static_cast<size_t>(img.channels);
  for (int y = 0; y < img.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&img.pixels[static_cast<size_t>(y) * stride]));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(f.get()) != 0) throw std::runtime_error(path + ": write failed");
}

void write_png_atomic(const std::string& path, const Image& image, int compression) {
  // Through the checks of every output (files.hpp): only a regular file is replaced.
  const std::string target = check_output_file(path, path);
  const std::string tmp = target + ".tmp";
  std::fclose(open_temp_file(tmp, path));
  TempPath guard(tmp, false);
  std::error_code ec;
  try {
    write_png(tmp, image, compression);
    check_output_file(target, path);
  } catch (...) {
    std::filesystem::remove(tmp, ec);
    throw;
  }
  std::filesystem::rename(tmp, target, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename the finished file into place");
  }
}

// libpng's simplified API: its errors come back as a return value and a message, never as a
// longjmp through this function's C++ objects (which would skip their destructors).
Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw std::runtime_error(path + ": not a readable PNG (" + png.message + ")");
  const bool alpha = (png.format & PNG_FORMAT_FLAG_ALPHA) != 0;
  png.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;  // palette and grey expanded, 8 bit
  Image img;
  img.width = static_cast<int>(png.width);
  img.height = static_cast<int>(png.height);
  img.channels = alpha ? 4 : 3;
  try {
    img.pixels.resize(PNG_IMAGE_SIZE(png));
  } catch (...) {
    png_image_free(&png);
    throw;
  }
  if (!png_image_finish_read(&png, nullptr, img.pixels.data(), 0, nullptr)) {
    const std::string why = png.message;
    png_image_free(&png);
    throw std::runtime_error(path + ": not a readable PNG (" + why + ")");
  }
  return img;
}

}  // namespace aif::render
