#include "aif/render/video.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace aif::render {

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = dirs.find(':', start);
    const std::string dir = dirs.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return "";
}

bool ffmpeg_has_x264(const std::string& ffmpeg) {
  const std::string cmd = "'" + ffmpeg + "' -hide_banner -encoders 2>/dev/null";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return false;
  char line[512];
  bool found = false;
  while (std::fgets(line, sizeof line, p))
    if (std::string(line).find(" libx264 ") != std::string::npos) found = true;
  ::pclose(p);
  return found;
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : path_(path), tmp_(path + ".tmp"), width_(width), height_(height) {
  if (width % 2 || height % 2) throw std::runtime_error("video size must be even");
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) throw std::runtime_error("ffmpeg not found on PATH (Debian package ffmpeg)");
  const bool x264 = ffmpeg_has_x264(ffmpeg);
  codec_ = x264 ? "libx264" : "mpeg4";
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", rate,
                                   "-i", "pipe:0"};
  if (x264)
    args.insert(args.end(), {"-c:v", "libx264", "-preset", "superfast", "-crf", "25", "-tune", "animation"});
  else
    args.insert(args.end(), {"-c:v", "mpeg4", "-q:v", "4"});
  args.insert(args.end(), {"-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4", tmp_});

  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
  ::fcntl(fds[1], F_SETFD, FD_CLOEXEC);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = ::posix_spawn(&pid_, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    throw std::runtime_error("cannot start ffmpeg");
  }
  fd_ = fds[1];
  // A dead ffmpeg must show up as a write error here, not kill us.
  ::signal(SIGPIPE, SIG_IGN);
  writer_ = std::thread([this] { writer_loop(); });
}

void VideoEncoder::writer_loop() {
  for (;;) {
    std::vector<uint8_t> frame;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing, all written
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    size_t done = 0;
    bool ok = true;
    while (done < frame.size()) {
      const ssize_t w = ::write(fd_, frame.data() + done, frame.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        ok = false;
        break;
      }
      done += static_cast<size_t>(w);
    }
    std::unique_lock lock(mutex_);
    if (!ok) {
      failed_ = true;
      queue_.clear();
      changed_.notify_all();
      return;
    }
    spare_.push_back(std::move(frame));
  }
}

void VideoEncoder::stop_writer() {
  if (!writer_.joinable()) return;
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  writer_.join();
}

VideoEncoder::~VideoEncoder() {
  if (pid_ > 0) ::kill(pid_, SIGTERM);  // unblocks a writer stuck on a full pipe
  stop_writer();
  if (fd_ >= 0) ::close(fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void VideoEncoder::write_frame(const std::vector<uint8_t>& rgb) {
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3;
  if (rgb.size() != n) throw std::runtime_error("video frame of the wrong size");
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return failed_ || queue_.size() < kQueueDepth; });
  if (failed_) throw std::runtime_error("ffmpeg stopped accepting frames");
  std::vector<uint8_t> frame;
  if (!spare_.empty()) {
    frame = std::move(spare_.back());
    spare_.pop_back();
  }
  frame.assign(rgb.begin(), rgb.end());
  queue_.push_back(std::move(frame));
  lock.unlock();
  changed_.notify_all();
}

void VideoEncoder::finish() {
  stop_writer();
  if (failed_) throw std::runtime_error("ffmpeg stopped accepting frames");
  ::close(fd_);
  fd_ = -1;
  int status = 0;
  ::waitpid(pid_, &status, 0);
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("ffmpeg failed to encode " + path_);
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot rename the finished video into place");
}

}  // namespace aif::render
