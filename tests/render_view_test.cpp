// `aif view` in a real GLFW window under Xvfb (xvfb-run): --screenshot exits 0 and writes a
// non-blank PNG of the requested size; --drive takes its primitives from synthetic key events
// and writes the run as a run folder that `aif fit` replays. Skips, saying why, when
// xvfb-run (or, for the keys, xdotool) is missing or no X server can start here.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "aif/render/image_io.hpp"
#include "cli_fixture.hpp"
#include "fit/csv_table.hpp"

namespace {

namespace fs = std::filesystem;

using aif::testing::slurp;

// `command` run by xvfb-run in a server of its own, its output in `log`. `no_server`: Xvfb
// itself could not start here (the test then skips).
struct XvfbRun {
  int status = -1;
  std::string output;
  bool no_server = false;
};

XvfbRun under_xvfb(const std::string& command, const fs::path& log) {
  const std::string cmd =
      "timeout 120 xvfb-run -a -s '-screen 0 1024x768x24' " + command + " >" + log.string() + " 2>&1";
  const int raw = std::system(cmd.c_str());
  XvfbRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.output = slurp(log);
  r.no_server = r.status != 0 && r.output.find("Xvfb failed to start") != std::string::npos;
  return r;
}

TEST(RenderView, ScreenshotUnderXvfb) {
  if (::access("/usr/bin/xvfb-run", X_OK) != 0) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
  const fs::path dir = fs::temp_directory_path() / ("aif_view_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path shot = dir / "shot.png", log = dir / "log";
  const XvfbRun run = under_xvfb(std::string(AIF_CLI_PATH) + " view --seed 4 --frames 20 --width 800 --height 450 " +
                                     "--screenshot " + shot.string(),
                                 log);
  if (run.no_server) GTEST_SKIP() << "no X server could start here: " << run.output;
  ASSERT_EQ(run.status, 0) << run.output;
  ASSERT_TRUE(fs::exists(shot)) << run.output;
  const aif::render::Image img = aif::render::read_png(shot.string());
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 450);
  std::set<uint32_t> colours;
  for (size_t i = 0; i + 2 < img.pixels.size(); i += static_cast<size_t>(img.channels))
    colours.insert((uint32_t{img.pixels[i]} << 16) | (uint32_t{img.pixels[i + 1]} << 8) | img.pixels[i + 2]);
  EXPECT_GT(colours.size(), 50u) << "screenshot looks blank";
  fs::remove_all(dir);
}

TEST(RenderView, DriveTakesItsStepsFromTheKeysUnderXvfb) {
  if (::access("/usr/bin/xvfb-run", X_OK) != 0) GTEST_SKIP() << "xvfb-run not installed (Debian xvfb)";
  if (::access("/usr/bin/xdotool", X_OK) != 0) GTEST_SKIP() << "xdotool not installed (Debian xdotool)";
  const fs::path dir = fs::temp_directory_path() / ("aif_drive_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "drive", log = dir / "log";
  const XvfbRun run = under_xvfb(std::string(AIF_SOURCE_DIR) + "/tests/drive_keys.sh " + std::string(AIF_CLI_PATH) +
                                     " " + out.string(),
                                 log);
  if (run.no_server) GTEST_SKIP() << "no X server could start here: " << run.output;
  const std::string& text = run.output;
  ASSERT_EQ(run.status, 0) << text;
  EXPECT_NE(text.find("wrote " + out.string()), std::string::npos) << text;
  // One step per press, in order; then the held key's steps, at least a few.
  const aif::fit::CsvTable steps = aif::fit::read_csv_table(out / "steps.csv");
  std::vector<std::string> policy;
  for (const auto& row : steps.rows) policy.push_back(row[steps.column("policy")]);
  const std::vector<std::string> pressed{"forward", "forward", "forward", "gentle_left", "gentle_left",
                                         "gentle_right", "reverse"};
  ASSERT_GE(policy.size(), pressed.size() + 3) << text;
  EXPECT_EQ(std::vector<std::string>(policy.begin(), policy.begin() + 7), pressed);
  for (size_t k = pressed.size(); k < policy.size(); ++k) EXPECT_EQ(policy[k], "left_arc") << k;
  // The panel's q came from a precision the choices never used: argmin stays the selection.
  const std::string config = slurp(out / "config.yaml");
  EXPECT_NE(config.find("selection: argmin"), std::string::npos);
  // aif fit replays the run: every step a decision, each the primitive pressed.
  const fs::path fit = dir / "fit";
  const std::string fit_cmd = std::string(AIF_CLI_PATH) + " fit --quiet --out " + fit.string() + " " + out.string() +
                              " >" + log.string() + " 2>&1";
  const int fit_raw = std::system(fit_cmd.c_str());
  ASSERT_TRUE(WIFEXITED(fit_raw) && WEXITSTATUS(fit_raw) == 0) << slurp(log);
  const std::string j = slurp(fit / "fit.json");
  EXPECT_NE(j.find("\"source\": \"replay\""), std::string::npos) << j;
  EXPECT_NE(j.find("\"decisions\": " + std::to_string(policy.size())), std::string::npos) << j;
  fs::remove_all(dir);
}

}  // namespace
