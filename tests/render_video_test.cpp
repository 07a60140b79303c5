// The pieces behind `aif render`'s outputs: the video encoder ignores SIGPIPE only while it
// lives and leaves nothing behind when dropped unfinished; a frame folder that is not
// committed leaves no trace, and a committed one replaces the old frames only.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "aif/render/frame_folder.hpp"
#include "aif/render/video.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aif::render;

class RenderOutputs : public aif::testing::ScratchFixture {
 protected:
  RenderOutputs() : ScratchFixture("aif_render_outputs_") {}
};

using aif::testing::file_names;

void on_sigpipe(int) {}

void (*sigpipe_handler())(int) {
  struct sigaction now {};
  sigaction(SIGPIPE, nullptr, &now);
  return now.sa_handler;
}

TEST_F(RenderOutputs, EncoderIgnoresSigpipeOnlyWhileItLives) {
  if (find_ffmpeg().empty()) GTEST_SKIP() << "ffmpeg not installed (Debian ffmpeg)";
  struct sigaction mine {}, before {};
  mine.sa_handler = on_sigpipe;
  sigemptyset(&mine.sa_mask);
  ASSERT_EQ(sigaction(SIGPIPE, &mine, &before), 0);
  {
    VideoEncoder video((dir_ / "v.mp4").string(), 64, 64, 30);
    EXPECT_EQ(sigpipe_handler(), SIG_IGN);
    video.write_frame(std::vector<uint8_t>(64 * 64 * 3, 128));
  }  // dropped without finish(): ffmpeg killed, partial files removed
  EXPECT_EQ(sigpipe_handler(), &on_sigpipe) << "SIGPIPE disposition not restored";
  sigaction(SIGPIPE, &before, nullptr);
  EXPECT_TRUE(file_names(dir_).empty()) << "left behind: " << file_names(dir_).front();
}

TEST_F(RenderOutputs, FinishedVideoIsRenamedIntoPlace) {
  if (find_ffmpeg().empty()) GTEST_SKIP() << "ffmpeg not installed (Debian ffmpeg)";
  VideoEncoder video((dir_ / "v.mp4").string(), 64, 64, 30);
  for (int k = 0; k < 5; ++k) video.write_frame(std::vector<uint8_t>(64 * 64 * 3, static_cast<uint8_t>(40 * k)));
  video.finish();
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"v.mp4"});
}

TEST_F(RenderOutputs, UncommittedFramesLeaveNoTrace) {
  const fs::path frames = dir_ / "frames";
  {
    FrameFolder f(frames.string());
    EXPECT_TRUE(fs::is_directory(f.staging()));
    f.write(0, Image{8, 8, 3, std::vector<uint8_t>(8 * 8 * 3, 9)});
  }  // a failed render: never committed
  EXPECT_TRUE(file_names(dir_).empty());
}

TEST_F(RenderOutputs, CommitReplacesOnlyOldFrames) {
  const fs::path frames = dir_ / "frames";
  fs::create_directories(frames);
  for (const char* n : {"frame_00000.png", "frame_00001.png", "frame_00002.png", "frame_x.png", "keep.txt"})
    std::ofstream(frames / n) << "old";
  FrameFolder f(frames.string());
  f.write(0, Image{8, 8, 3, std::vector<uint8_t>(8 * 8 * 3, 9)});
  f.commit();
  EXPECT_EQ(file_names(frames), (std::vector<std::string>{"frame_00000.png", "frame_x.png", "keep.txt"}));
  EXPECT_GT(fs::file_size(frames / "frame_00000.png"), 3u) << "the old frame 0 was kept";
  EXPECT_EQ(file_names(dir_), std::vector<std::string>{"frames"});
  EXPECT_TRUE(FrameFolder::is_frame_name("frame_00012.png"));
  EXPECT_FALSE(FrameFolder::is_frame_name("frame_.png"));
  EXPECT_FALSE(FrameFolder::is_frame_name("frame_1a.png"));
}

}  // namespace
