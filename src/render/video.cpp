#include "aif/render/video.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "aif/files.hpp"
#include "render/child_process.hpp"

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
  std::string encoders;
  if (!program_output({ffmpeg, "-hide_banner", "-encoders"}, encoders)) return false;
  return encoders.find(" libx264 ") != std::string::npos;
}

namespace {

// Moves `fd` to a number above stdin/stdout/stderr, close-on-exec. A pipe made while fd 0 was
// closed gets fd 0 for its read end: dup2(0, 0) in the child would then be a no-op that leaves
// close-on-exec set, and ffmpeg would start without its input.
int above_stdio(int fd) {
  if (fd > STDERR_FILENO) return fd;
  const int moved = ::fcntl(fd, F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
  const int saved = errno;
  ::close(fd);
  errno = saved;
  return moved;
}

// The last non-empty line of a (small) text file, or "".
std::string last_line(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return "";
  std::string last;
  char buf[1024];
  while (std::fgets(buf, sizeof buf, f)) {
    std::string line(buf);
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' '))
      line.pop_back();
    if (!line.empty()) last = line;
  }
  std::fclose(f);
  return last;
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height) {
  if (width % 2 || height % 2) throw std::runtime_error("video size must be even");
  // Through the checks of every output (files.hpp): only a regular file is replaced; the
  // temporary video and ffmpeg's log are made afresh by us, and removed on SIGINT and SIGTERM.
  target_ = check_output_file(path, path);
  tmp_ = target_ + ".tmp";
  log_ = target_ + ".tmp.log";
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
  args.insert(args.end(), {"-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",
                   // "file:" makes the name a file whatever it starts with ("-y.mp4") or holds
                   // (a ":" that would name a protocol).
                   "file:" + tmp_});

  std::fclose(open_temp_file(tmp_, path_));
  made_tmp_ = true;
  tmp_guard_ = TempPath(tmp_, false);
  std::FILE* log = nullptr;
  try {
    log = open_temp_file(log_, path_);
    made_log_ = true;
  } catch (...) {
    remove_temporaries();
    throw;
  }
  log_guard_ = TempPath(log_, false);
  const int log_fd = ::fcntl(::fileno(log), F_DUPFD_CLOEXEC, STDERR_FILENO + 1);
  std::fclose(log);
  if (log_fd < 0) {
    remove_temporaries();
    throw std::runtime_error(std::string("dup: ") + std::strerror(errno));
  }

  // Both ends close-on-exec, so no other child inherits the pipe (ffmpeg gets the read end as
  // its stdin through dup2, which clears the flag on the copy).
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::close(log_fd);
    remove_temporaries();
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  const int read_end = above_stdio(fds[0]);
  const int write_end = above_stdio(fds[1]);
  if (read_end < 0 || write_end < 0) {
    if (read_end >= 0) ::close(read_end);
    if (write_end >= 0) ::close(write_end);
    ::close(log_fd);
    remove_temporaries();
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, read_end, STDIN_FILENO);
  // ffmpeg's messages go to a log beside the .tmp, so a failure can say why in one line.
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  int rc = 0;
  pid_ = spawn_program(args, &actions, rc, &child_guard_);  // SIGINT or SIGTERM from here on stops it
  posix_spawn_file_actions_destroy(&actions);
  ::close(read_end);
  ::close(log_fd);
  if (pid_ < 0) {
    pid_ = -1;
    ::close(write_end);
    remove_temporaries();
    throw std::runtime_error("cannot start " + ffmpeg + ": " + std::strerror(rc));
  }
  fd_ = write_end;
  // A dead ffmpeg must show up as a write error (EPIPE) here, not kill us; only while this
  // encoder lives: the destructor puts the previous disposition back.
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigpipe_saved_ = ::sigaction(SIGPIPE, &ignore, &old_sigpipe_) == 0;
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
    child_guard_.release();
  }
  if (sigpipe_saved_) ::sigaction(SIGPIPE, &old_sigpipe_, nullptr);
  remove_temporaries();
}

void VideoEncoder::remove_temporaries() {
  // Only what this encoder made: a FIFO in the way of the log is the user's.
  std::error_code ec;
  if (made_tmp_) std::filesystem::remove(tmp_, ec);
  if (made_log_) std::filesystem::remove(log_, ec);
  made_tmp_ = made_log_ = false;
  tmp_guard_.release();
  log_guard_.release();
}

int VideoEncoder::close_and_wait() {
  stop_writer();
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  if (pid_ > 0) ::waitpid(pid_, &status, 0);
  child_guard_.release();
  pid_ = -1;
  return status;
}

void VideoEncoder::fail(const std::string& what, int status) const {
  std::string msg = what;
  if (WIFEXITED(status)) msg += " (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
  if (WIFSIGNALED(status)) msg += " (killed by signal " + std::to_string(WTERMSIG(status)) + ")";
  const std::string said = last_line(log_);
  if (!said.empty()) msg += ": " + said;
  throw std::runtime_error(msg);
}

void VideoEncoder::write_frame(const std::vector<uint8_t>& rgb) {
  const size_t n = static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3;
  if (rgb.size() != n) throw std::runtime_error("video frame of the wrong size");
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return failed_ || queue_.size() < kQueueDepth; });
  if (failed_) {
    lock.unlock();
    // ffmpeg has gone: let it finish writing its messages, then say what it said.
    fail("ffmpeg stopped accepting frames for " + path_, close_and_wait());
  }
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
  const bool write_failed = failed_;  // the writer has stopped: no lock needed
  const int status = close_and_wait();
  if (write_failed) fail("ffmpeg stopped accepting frames for " + path_, status);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("ffmpeg failed to encode " + path_, status);
  check_output_file(target_, path_);  // another program may have put something there meanwhile
  std::error_code ec;
  std::filesystem::rename(tmp_, target_, ec);
  if (ec) throw std::runtime_error(path_ + ": cannot rename the finished video into place: " + ec.message());
  made_tmp_ = false;
  tmp_guard_.release();
  remove_temporaries();  // the log
}

}  // namespace aif::render
