// `aif view --screenshot` in a real GLFW window under Xvfb (xvfb-run): exits 0 and writes a
// non-blank PNG of the requested size. Skips, saying why, when xvfb-run is missing or no X
// server can start here.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "aif/render/image_io.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(RenderView, ScreenshotUnderXvfb) {
  if (::access("/usr/bin/xvfb-run", X_OK) != 0) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
  const fs::path dir = fs::temp_directory_path() / ("aif_view_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path shot = dir / "shot.png", log = dir / "log";
  const std::string cmd = "timeout 120 xvfb-run -a -s '-screen 0 1024x768x24' " + std::string(AIF_CLI_PATH) +
                          " view --seed 4 --frames 20 --width 800 --height 450 --screenshot " +
                          shot.string() + " >" + log.string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  const std::string out = slurp(log);
  if (status != 0 && out.find("Xvfb failed to start") != std::string::npos)
    GTEST_SKIP() << "no X server could start here: " << out;
  ASSERT_EQ(status, 0) << out;
  ASSERT_TRUE(fs::exists(shot)) << out;
  const aif::render::Image img = aif::render::read_png(shot.string());
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 450);
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < img.pixels.size(); i += static_cast<size_t>(img.channels))
    colours.insert((uint32_t{img.pixels[i]} << 16) | (uint32_t{img.pixels[i + 1]} << 8) | img.pixels[i + 2]);
  EXPECT_GT(colours.size(), 50u) << "screenshot looks blank";
  fs::remove_all(dir);
}

}  // namespace
