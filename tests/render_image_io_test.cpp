// PNG files round trip; broken ones (not a PNG, cut short mid-image) throw instead of crashing
// (libpng's errors must not longjmp past C++ objects); RGBA -> RGB keeps the colour bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "aif/render/image_io.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aif::render;

class ImageIo : public aif::testing::ScratchFixture {
 protected:
  ImageIo() : ScratchFixture("aif_image_io_") {}
};

Image gradient(int w, int h, int channels) {
  Image img{w, h, channels, {}};
  img.pixels.resize(static_cast<size_t>(w * h * channels));
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = static_cast<uint8_t>((i * 7) % 251);
  return img;
}

TEST_F(ImageIo, RoundTripsRgbAndRgba) {
  for (const int channels : {3, 4}) {
    const Image img = gradient(37, 21, channels);
    const std::string path = (dir_ / ("img" + std::to_string(channels) + ".png")).string();
    write_png_atomic(path, img);
    const Image back = read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 21);
    EXPECT_EQ(back.channels, channels);
    EXPECT_EQ(back.pixels, img.pixels);
    EXPECT_FALSE(fs::exists(path + ".tmp"));
  }
}

TEST_F(ImageIo, BrokenFilesThrow) {
  const fs::path text = dir_ / "text.png";
  std::ofstream(text) << "not a png at all";
  EXPECT_THROW(read_png(text.string()), std::runtime_error);
  EXPECT_THROW(read_png((dir_ / "missing.png").string()), std::runtime_error);
  // A real PNG cut off in the middle of its image data: libpng fails inside the read.
  const fs::path whole = dir_ / "whole.png", cut = dir_ / "cut.png";
  write_png(whole.string(), gradient(200, 200, 3), 0);
  const auto size = fs::file_size(whole);
  fs::copy_file(whole, cut);
  fs::resize_file(cut, size / 2);
  EXPECT_THROW(read_png(cut.string()), std::runtime_error);
}

TEST(ImageConvert, RgbaToRgbDropsAlpha) {
  const std::vector<uint8_t> rgba = {1, 2, 3, 255, 4, 5, 6, 0, 7, 8, 9, 128};
  std::vector<uint8_t> rgb;
  rgba_to_rgb(rgba, rgb);
  EXPECT_EQ(rgb, (std::vector<uint8_t>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

}  // namespace
