#include "aif/render/frame_folder.hpp"

#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "aif/error.hpp"
#include "aif/files.hpp"

namespace aif::render {

namespace fs = std::filesystem;

namespace {

// "out/frames/" and "out/frames" are the same folder; the sibling needs its bare name.
fs::path without_trailing_separator(const std::string& dir) {
  fs::path p = fs::path(dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

}  // namespace

std::string FrameFolder::frame_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05d.png", index);
  return name;
}

bool FrameFolder::is_frame_name(const std::string& name) {
  const std::string head = "frame_", tail = ".png";
  if (name.size() <= head.size() + tail.size() || name.compare(0, head.size(), head) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return false;
  for (size_t i = head.size(); i < name.size() - tail.size(); ++i)
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return false;
  return true;
}

FrameFolder::FrameFolder(const std::string& dir) {
  const fs::path d = without_trailing_separator(dir);
  dir_ = d.string();
  staging_ = dir_ + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  // Frames go into a folder of ours only: never over a file, a device or a mount point.
  if (fs::exists(fs::symlink_status(dir_, ec)) && !fs::is_directory(dir_, ec))
    throw InputError("--frames-dir " + dir + ": exists and is not a folder");
  // The frames are written beside it and renamed into it: a mount point is another file system.
  if (fs::is_directory(dir_, ec) && is_mount_point(dir_))
    throw InputError("--frames-dir " + dir + ": is a mount point; name a folder in it");
  fs::remove_all(staging_, ec);  // a crashed run of a process with our pid
  if (!fs::create_directory(staging_, ec) || ec)
    throw std::runtime_error(staging_ + ": cannot create the temporary frames folder" +
                             (ec ? ": " + ec.message() : std::string()));
  temp_ = TempPath(staging_, true);
}

FrameFolder::~FrameFolder() {
  if (committed_) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void FrameFolder::write(int index, const Image& frame) {
  write_png((fs::path(staging_) / frame_name(index)).string(), frame, 1);
}

void FrameFolder::commit() {
  temp_.release();
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    // Nothing to replace: the whole folder moves into place in one rename.
    fs::rename(staging_, dir_, ec);
    if (ec) throw std::runtime_error(dir_ + ": cannot move the frames into place: " + ec.message());
    committed_ = true;
    return;
  }
  // The old frames go first (a shorter run must not keep a longer one's tail), then ours.
  std::vector<fs::path> old;
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (is_frame_name(entry.path().filename().string())) old.push_back(entry.path());
  if (ec) throw std::runtime_error(dir_ + ": cannot list the folder: " + ec.message());
  for (const fs::path& p : old)
    if (!fs::remove(p, ec) && ec)
      throw std::runtime_error(p.string() + ": cannot remove the old frame: " + ec.message());
  for (const auto& entry : fs::directory_iterator(staging_)) {
    fs::rename(entry.path(), fs::path(dir_) / entry.path().filename(), ec);
    if (ec) throw std::runtime_error(dir_ + ": cannot move the frames into place: " + ec.message());
  }
  fs::remove_all(staging_, ec);
  committed_ = true;
}

}  // namespace aif::render
