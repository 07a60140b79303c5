// Video out through ffmpeg in a child process: raw rgb24 frames down a pipe, encoded with
// libx264 (or MPEG-4 part 2 when this ffmpeg has no x264) into an .mp4 written under a
// temporary name and renamed when ffmpeg has finished it. Frames are handed to a writer thread
// (a few frames deep), so rendering the next frame overlaps with ffmpeg encoding this one.
// ffmpeg's own messages go to FILE.tmp.log, whose last line ends the error when it fails;
// SIGPIPE is ignored only while an encoder lives.
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "aif/temp_paths.hpp"

namespace aif::render {

// Path of ffmpeg on PATH, or "" when there is none.
std::string find_ffmpeg();
// Does this ffmpeg list the libx264 encoder?
bool ffmpeg_has_x264(const std::string& ffmpeg);

class VideoEncoder {
 public:
  // Starts ffmpeg; throws std::runtime_error when it cannot. Width and height must be even.
  VideoEncoder(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();  // without finish(): kills ffmpeg and removes the partial file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame, width * height * 3 bytes, top row first (copied; waits only while the queue is
  // full). Throws when ffmpeg has gone away.
  void write_frame(const std::vector<uint8_t>& rgb);
  // Closes the pipe, waits for ffmpeg, renames the file into place. Throws on failure, with
  // the last line ffmpeg wrote.
  void finish();

  const std::string& codec() const { return codec_; }

 private:
  void remove_temporaries();
  std::string path_, target_, tmp_, log_, codec_;  // target_: path_ with a link resolved
  TempPath tmp_guard_, log_guard_;  // removed on SIGINT and SIGTERM
  TempChild child_guard_;           // ffmpeg, killed first
  bool made_tmp_ = false, made_log_ = false;
  int width_, height_;
  int fd_ = -1;
  pid_t pid_ = -1;
  struct sigaction old_sigpipe_ {};
  bool sigpipe_saved_ = false;

  void writer_loop();
  void stop_writer();
  // Stops the writer, closes the pipe and waits for ffmpeg; its wait status.
  int close_and_wait();
  // Throws `what`, ffmpeg's exit status and the last line of its log.
  [[noreturn]] void fail(const std::string& what, int status) const;
  static constexpr size_t kQueueDepth = 3;
  std::thread writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<uint8_t>> queue_;
  std::vector<std::vector<uint8_t>> spare_;  // recycled frame buffers
  bool closing_ = false;
  bool failed_ = false;
};

}  // namespace aif::render
