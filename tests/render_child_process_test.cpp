// Child processes start from an argument vector, never a shell: a program whose path holds
// quotes, "$(...)", backticks, ";" or spaces runs as itself and nothing else runs; an output
// named like an option ("-y.mp4") is written as a file. And no source of aif calls a shell.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "render/child_process.hpp"
#include "aif/render/video.hpp"
#include "cli_fixture.hpp"

namespace {

namespace fs = std::filesystem;
using namespace aif::render;

class ChildProcess : public aif::testing::ScratchFixture {
 protected:
  ChildProcess() : ScratchFixture("aif_child_process_") {}
};

// Folder names a shell would read as code; each one, if run by a shell, makes `marker`.
std::vector<std::string> hostile_names(const fs::path& marker) {
  const std::string m = marker.string();
  return {"it's", "a\"b", "$(touch " + m + ")", "`touch " + m + "`", "x'; touch " + m + "; '",
          "two words", "-rf", "new\nline", "semi;colon &amp"};
}

TEST_F(ChildProcess, ProgramPathsAreNeverReadByAShell) {
  const fs::path marker = dir_ / "ran";
  for (const std::string& name : hostile_names(marker)) {
    const fs::path bin = dir_ / name;
    fs::create_directories(bin);
    std::ofstream(bin / "prog") << "#!/bin/sh\necho \"args:$#:$1\"\n";
    fs::permissions(bin / "prog", fs::perms::owner_all);
    std::string out;
    ASSERT_TRUE(program_output({(bin / "prog").string(), "$(touch " + marker.string() + ")"}, out)) << name;
    EXPECT_EQ(out, "args:1:$(touch " + marker.string() + ")\n") << name;
    EXPECT_FALSE(fs::exists(marker)) << "a shell ran the name " << name;
    fs::remove_all(bin);
  }
}

TEST_F(ChildProcess, FailuresAndLongOutputs) {
  std::string out;
  EXPECT_FALSE(program_output({(dir_ / "missing").string()}, out));
  EXPECT_FALSE(program_output({}, out));
  EXPECT_FALSE(program_output({"/bin/false"}, out));
  // More than the limit: cut there, and the child is not left blocked on a full pipe.
  ASSERT_TRUE(program_output({"/bin/sh", "-c", "head -c 200000 /dev/zero"}, out, 1000));
  EXPECT_EQ(out.size(), 1000u);
}

TEST_F(ChildProcess, FfmpegOnAHostilePathIsProbedWithoutAShell) {
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) GTEST_SKIP() << "ffmpeg not installed (Debian ffmpeg)";
  const bool x264 = ffmpeg_has_x264(ffmpeg);
  const fs::path marker = dir_ / "ran";
  for (const std::string& name : hostile_names(marker)) {
    const fs::path bin = dir_ / name;
    fs::create_directories(bin);
    fs::create_symlink(ffmpeg, bin / "ffmpeg");
    EXPECT_EQ(ffmpeg_has_x264((bin / "ffmpeg").string()), x264) << name;
    EXPECT_FALSE(fs::exists(marker)) << "a shell ran the name " << name;
    fs::remove_all(bin);
  }
}

// Names that would read as ffmpeg options or protocols are written as the files they name.
TEST_F(ChildProcess, VideoNamesThatLookLikeOptionsAreFiles) {
  if (find_ffmpeg().empty()) GTEST_SKIP() << "ffmpeg not installed (Debian ffmpeg)";
  const fs::path cwd = fs::current_path();
  fs::current_path(dir_);
  for (const std::string name : {"-y.mp4", "-i.mp4", "http:x.mp4", "--.mp4"}) {
    VideoEncoder video(name, 64, 64, 30);
    for (int k = 0; k < 3; ++k) video.write_frame(std::vector<uint8_t>(64 * 64 * 3, 50));
    video.finish();
    EXPECT_GT(fs::file_size(dir_ / name), 100u) << name;
    EXPECT_EQ(aif::testing::file_names(dir_), std::vector<std::string>{name});
    fs::remove(dir_ / name);
  }
  fs::current_path(cwd);
}

// The guard of the class: no file of aif's sources or apps calls a shell.
TEST(NoShell, NoSourceCallsAShell) {
  const std::regex shell(R"(\b(popen|system|execl|execlp|execvp|wordexp)\(|"/bin/sh"|"sh",)");
  for (const char* top : {"src", "apps", "include", "python/src"}) {
    const fs::path root = fs::path(AIF_SOURCE_DIR) / top;
    if (!fs::exists(root)) continue;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".cpp" && ext != ".hpp" && ext != ".h" && ext != ".inl") continue;
      const std::string text = aif::testing::slurp(e.path());
      std::smatch m;
      EXPECT_FALSE(std::regex_search(text, m, shell)) << e.path() << " calls a shell: " << m.str();
    }
  }
}

}  // namespace
