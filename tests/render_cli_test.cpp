// `aif render` end to end: a short mp4 (also with stdin closed, when the pipe to ffmpeg gets
// fd 0), --frames-dir with exactly the frames of the last run, an ffmpeg that fails (its last
// line in the one error line, no output left). Its bad input: Cli.BadInputTable (cli_test.cpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "aif/render/frame_folder.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using aif::render::FrameFolder;
using aif::testing::CliResult;

// Short and small: no calibration, 320x180 (kSmall), quiet where the summary is not looked at.
const std::string kFast = "render --seed 3 --no-calibrate ";
const std::string kSmall = "--width 320 --height 180 ";
const std::string kQuiet = kFast + kSmall + "--quiet ";

bool have_ffmpeg() {
  for (const char* d : {"/usr/bin/ffmpeg", "/usr/local/bin/ffmpeg", "/bin/ffmpeg"})
    if (::access(d, X_OK) == 0) return true;
  return false;
}

int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

class RenderCli : public aif::testing::CliFixture {
 protected:
  RenderCli() : CliFixture("aif_render_cli_") {}

  // Everything in the scratch folder except the captured stdout and stderr.
  std::vector<std::string> outputs() const {
    std::vector<std::string> names = aif::testing::file_names(dir_);
    std::erase_if(names, [](const std::string& n) { return n == "stdout" || n == "stderr"; });
    return names;
  }
  static std::vector<std::string> frames_in(const fs::path& d) { return aif::testing::file_names(d); }
  void expect_egl(const CliResult& r) {
    if (r.status == 1 && r.err.find("EGL") != std::string::npos)
      GTEST_SKIP() << "no offscreen OpenGL here: " << r.err;
  }
};

TEST_F(RenderCli, ShortVideo) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not installed (Debian ffmpeg)";
  const fs::path mp4 = dir_ / "sub" / "v.mp4";
  const CliResult r = run(kFast + kSmall + "--frames 10 --out " + mp4.string());
  expect_egl(r);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(fs::exists(mp4));
  EXPECT_GT(fs::file_size(mp4), 1000u);
  EXPECT_EQ(frames_in(dir_ / "sub"), std::vector<std::string>{"v.mp4"}) << "a .tmp or log left behind";
  EXPECT_NE(r.out.find("10 frames at 320x180"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + mp4.string() + "\n"), std::string::npos) << r.out;
  // Not a terminal: plain progress lines (the first and the last at least), no carriage return.
  EXPECT_TRUE(aif::testing::plain_progress(r.err, "aif render", 2));
  EXPECT_NE(r.err.find("aif render: frame 10, "), std::string::npos) << r.err;
}

// --quiet: no progress, and one line naming what was written.
TEST_F(RenderCli, QuietStillNamesTheOutputs) {
  const fs::path frames = dir_ / "f";
  const CliResult r = run(kQuiet + "--frames 3 --frames-dir " + frames.string(), "AIF_PROGRESS_SECONDS=0");
  expect_egl(r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "wrote 3 frames to " + frames.string() + "/\n");
  const CliResult p = run(kFast + kSmall + "--frames 3 --frames-dir " + frames.string(), "AIF_PROGRESS_SECONDS=0");
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_TRUE(aif::testing::plain_progress(p.err, "aif render", 4)) << "a line per frame with the interval 0";
}

// With stdin closed the pipe's read end is fd 0; ffmpeg must still get it as its input.
TEST_F(RenderCli, ShortVideoWithStdinClosed) {
  if (!have_ffmpeg()) GTEST_SKIP() << "ffmpeg not installed (Debian ffmpeg)";
  const fs::path mp4 = dir_ / "v.mp4";
  const CliResult r = run(kQuiet + "--frames 5 --out " + mp4.string() + " 0<&-");
  expect_egl(r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(mp4), 1000u);
}

TEST_F(RenderCli, FramesDirHoldsExactlyTheLastRunsFrames) {
  const fs::path frames = dir_ / "frames";
  CliResult r = run(kQuiet + "--frames 12 --frames-dir " + frames.string());
  expect_egl(r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(frames_in(frames).size(), 12u);
  std::ofstream(frames / "notes.txt") << "not a frame: kept";
  // A shorter run replaces the longer one's frames (none of frame_00005 ... frame_00011 stay).
  r = run(kQuiet + "--frames 5 --frames-dir " + frames.string() + "/");
  ASSERT_EQ(r.status, 0) << r.err;
  std::vector<std::string> expect;
  for (int k = 0; k < 5; ++k) expect.push_back(FrameFolder::frame_name(k));
  expect.push_back("notes.txt");
  EXPECT_EQ(frames_in(frames), expect);
  EXPECT_EQ(outputs(), std::vector<std::string>{"frames"}) << "the temporary frames folder was left";
}

// An ffmpeg that fails: the error line ends with what it said last; no video, no frames,
// nothing temporary left.
TEST_F(RenderCli, FailingFfmpegIsReportedWithItsLastLine) {
  const fs::path bin = dir_ / "bin";
  fs::create_directories(bin);
  std::ofstream(bin / "ffmpeg") << "#!/bin/sh\necho 'some notice' >&2\necho 'fake: broken encoder' >&2\nexit 1\n";
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const CliResult r = run(kQuiet + "--frames 30 --out " + (dir_ / "v.mp4").string() + " --frames-dir " +
                              (dir_ / "frames").string(),
                          "PATH=" + bin.string() + ":/usr/bin:/bin");
  expect_egl(r);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("v.mp4"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fake: broken encoder"), std::string::npos) << r.err;
  EXPECT_EQ(outputs(), std::vector<std::string>{"bin"});
}

TEST_F(RenderCli, OverlaySwitchesParse) {
  // Every overlay can be switched off, and the default is all three (the help says so).
  const CliResult help = run("render --help");
  ASSERT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("--overlays"), std::string::npos);
  EXPECT_NE(help.out.find("rays,rollouts,trail"), std::string::npos) << help.out;
  const CliResult r = run(kQuiet + "--frames 2 --overlays trail,rays --frames-dir " + (dir_ / "f").string());
  expect_egl(r);
  EXPECT_EQ(r.status, 0) << r.err;
  const CliResult none = run(kQuiet + "--frames 2 --overlays none --no-panel --frames-dir " + (dir_ / "g").string());
  EXPECT_EQ(none.status, 0) << none.err;
}

// --map object draws the object search's belief; with the object's place given there is none,
// and the command says so in one line before it renders anything (exit 2).
TEST_F(RenderCli, ObjectMapNeedsTheObjectUnknown) {
  const CliResult r = run(kQuiet + "--frames 2 --map object --set task.object_known=false --frames-dir " +
                          (dir_ / "f").string());
  expect_egl(r);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "f")) << r.err;
  const CliResult known = run(kQuiet + "--frames 2 --map object --frames-dir " + (dir_ / "g").string());
  EXPECT_EQ(known.status, 2) << known.err;
  EXPECT_EQ(count_lines(known.err), 1) << known.err;
  EXPECT_NE(known.err.find("aif: --map object: "), std::string::npos) << known.err;
  EXPECT_NE(known.err.find("task.object_known: false"), std::string::npos) << known.err;
  EXPECT_FALSE(fs::exists(dir_ / "g"));
  const CliResult bad = run(kQuiet + "--frames 2 --map heat --frames-dir " + (dir_ / "h").string());
  EXPECT_NE(bad.err.find("expected none, occupancy, uncertainty, visits or object"), std::string::npos) << bad.err;
}

}  // namespace
