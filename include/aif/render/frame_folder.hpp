// `aif render --frames-dir DIR`: PNG frames frame_00000.png, ... written into a sibling
// temporary folder DIR.partial-<pid>, and moved into DIR only when the whole render has
// succeeded, replacing the frame_*.png an earlier (maybe longer) run left there. A failed
// render leaves DIR as it was and removes the temporary folder, so DIR never holds a
// half-written set or a mix of two runs (a killed process can leave only the temporary folder).
#pragma once

#include <string>

#include "aif/render/image_io.hpp"
#include "aif/temp_paths.hpp"

namespace aif::render {

class FrameFolder {
 public:
  // Creates the temporary folder beside `dir` (whose parent must exist); throws
  // std::runtime_error when it cannot.
  explicit FrameFolder(const std::string& dir);
  ~FrameFolder();  // without commit(): removes the temporary folder and what is in it
  FrameFolder(const FrameFolder&) = delete;
  FrameFolder& operator=(const FrameFolder&) = delete;

  // Writes frame number `index` (frame_%05d.png, fast compression).
  void write(int index, const Image& frame);
  // Makes `dir` hold exactly the frames written (other files in it are kept). Throws
  // std::runtime_error on failure.
  void commit();

  const std::string& staging() const { return staging_; }
  static std::string frame_name(int index);
  // Is `name` one of ours (frame_<digits>.png)?
  static bool is_frame_name(const std::string& name);

 private:
  std::string dir_, staging_;
  TempPath temp_;  // staging_, removed on SIGINT and SIGTERM
  bool committed_ = false;
};

}  // namespace aif::render
