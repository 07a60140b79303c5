#include "aif/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>

#include "aif/error.hpp"

namespace aif {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  // A folder opens fine as an ifstream on Linux and only fails on read; say so up front.
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path + ": cannot open file (a directory)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read file");
  return text.str();
}

std::vector<fs::directory_entry> list_folder(const std::string& path) {
  std::vector<fs::directory_entry> out;
  std::error_code ec;
  // Range-for would call operator++, which throws filesystem_error; increment(ec) does not.
  fs::directory_iterator it(path, ec), end;
  while (!ec && it != end) {
    out.push_back(*it);
    it.increment(ec);
  }
  if (ec) throw InputError(path + ": cannot list the folder: " + ec.message());
  std::sort(out.begin(), out.end(),
            [](const fs::directory_entry& a, const fs::directory_entry& b) { return a.path() < b.path(); });
  return out;
}

void throw_file_error(const std::string& what, int err) {
  const std::string message = what + ": " + std::strerror(err);
  switch (err) {
    // The path given is wrong: bad input.
    case ENOENT: case ENOTDIR: case EISDIR: case EACCES: case EPERM: case EROFS: case EEXIST:
    case ENOTEMPTY: case ENAMETOOLONG: case ELOOP: case EXDEV: case EBUSY:
      throw InputError(message);
    // The system failed (ENOSPC, EDQUOT, EIO, EMFILE, ...).
    default:
      throw IoError(message);
  }
}

namespace {

// The target as it will be renamed: absolute, "." and ".." and a trailing "/" gone, symbolic
// links resolved (a link to a folder has the folder replaced, and still points to it).
fs::path resolved(const std::string& target) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(target), ec).lexically_normal();
  if (!p.has_filename() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return ec ? p : canonical;
}

std::string random_suffix() {
  static thread_local std::mt19937_64 rng{std::random_device{}() ^
                                          (static_cast<uint64_t>(::getpid()) << 32)};
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(rng()));
  return buf;
}

// The first entry of the existing folder `dir` that `contents` does not allow, as messages
// name it ("notes.txt", "the folder topdown.png"); "" if none.
std::string foreign_entry(const fs::path& dir, StagedFolder::Contents contents) {
  for (const fs::directory_entry& e : list_folder(dir.string())) {
    if (contents.replaceable(e)) continue;
    std::error_code ec;
    const std::string name = e.path().filename().string();
    if (e.is_symlink(ec)) return "the symbolic link " + name;
    if (e.is_directory(ec)) return "the folder " + name;
    return name;
  }
  return "";
}

}  // namespace

void StagedFolder::check(const std::string& target, const std::string& what, Contents contents) {
  const std::string where = what + " " + target;
  if (target.empty()) throw InputError(what + ": expected a folder name, got \"\"");
  const fs::path t = resolved(target);
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  if (!ec) {
    const auto [end, rest] = std::mismatch(t.begin(), t.end(), cwd.begin(), cwd.end());
    if (end == t.end())
      throw InputError(where + ": is the current folder or one above it; name a folder of its own "
                               "(the outputs replace the folder whole)");
  }
  if (fs::is_symlink(fs::symlink_status(t, ec)))  // resolved() leaves only a dangling one
    throw InputError(where + ": is a symbolic link to nothing");
  const fs::file_status st = fs::status(t, ec);
  if (fs::exists(st)) {
    if (!fs::is_directory(st)) throw InputError(where + ": exists and is not a folder");
    const std::string foreign = foreign_entry(t, contents);
    if (!foreign.empty()) {
      throw InputError(where + ": holds " + foreign + ", which is not " + contents.described +
                       "; name a new or empty folder, or one holding only such files (they are "
                       "replaced whole)");
    }
    if (::access(t.c_str(), W_OK) != 0) throw InputError(where + ": the output folder is not writable");
    if (::access(t.parent_path().c_str(), W_OK) != 0) {
      throw InputError(where + ": the folder above it is not writable (the outputs are written "
                               "beside the output folder and renamed into place)");
    }
    return;
  }
  fs::path parent = t.parent_path();
  while (!fs::exists(fs::symlink_status(parent, ec)) && parent.has_relative_path())
    parent = parent.parent_path();
  if (!fs::is_directory(parent, ec))
    throw InputError(where + ": cannot create the output folder: " + parent.string() + " is not a folder");
  if (::access(parent.c_str(), W_OK) != 0)
    throw InputError(where + ": cannot create the output folder: " + parent.string() + " is not writable");
}

StagedFolder::StagedFolder(const std::string& target, const std::string& what, Contents contents)
    : target_(resolved(target)), given_(target), what_(what + " " + target), contents_(contents) {
  check(target, what, contents);
  std::error_code ec;
  const fs::path parent = target_.parent_path();
  std::vector<fs::path> missing;
  for (fs::path p = parent; !fs::exists(fs::symlink_status(p, ec)) && p.has_relative_path(); p = p.parent_path())
    missing.push_back(p);
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (::mkdir(it->c_str(), 0777) == 0) {
      made_.push_back(*it);
    } else if (errno != EEXIST) {
      const int err = errno;
      clean_up();  // the folders made so far
      throw_file_error(what_ + ": cannot create the output folder", err);
    }
  }
  for (int attempt = 0;; ++attempt) {
    const fs::path p = parent / (target_.filename().string() + ".aif-tmp-" + random_suffix());
    // mkdir, not mkdtemp: the folder gets the usual mode (0777 less the umask), not 0700.
    if (::mkdir(p.c_str(), 0777) == 0) {
      staging_ = p.string();
      break;
    }
    if (errno != EEXIST || attempt == 100) {
      const int err = errno;
      clean_up();
      throw_file_error(what_ + ": cannot create a folder beside it for the outputs", err);
    }
  }
}

StagedFolder::~StagedFolder() { clean_up(); }

std::string StagedFolder::as_target(const std::string& message) const {
  std::string out = message;
  std::string shown = fs::path(given_).lexically_normal().string();
  while (shown.size() > 1 && shown.back() == '/') shown.pop_back();
  for (size_t at = out.find(staging_); !staging_.empty() && at != std::string::npos;
       at = out.find(staging_, at + shown.size()))
    out.replace(at, staging_.size(), shown);
  return out;
}

void StagedFolder::clean_up() {
  if (committed_) return;
  std::error_code ec;
  if (!staging_.empty()) fs::remove_all(staging_, ec);
  staging_.clear();
  // Only the folders this made, and only while empty.
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ec);
  made_.clear();
}

void StagedFolder::commit() {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    if (::rename(staging_.c_str(), target_.c_str()) == 0) {
      committed_ = true;
      return;
    }
    // Made meanwhile by another program: replaced as below if it holds only what may go.
    const int err = errno;
    if (err != EEXIST && err != ENOTEMPTY) throw_file_error(what_ + ": cannot move the outputs into place", err);
  }
  if (!fs::is_directory(fs::symlink_status(target_, ec))) throw InputError(what_ + ": exists and is not a folder");
  const std::string foreign = foreign_entry(target_, contents_);
  if (!foreign.empty())
    throw InputError(what_ + ": holds " + foreign + " (written meanwhile), which is not " + contents_.described);
#ifdef RENAME_EXCHANGE
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    fs::remove_all(staging_, ec);  // now the earlier outputs
    return;
  }
  const int err = errno;
  if (err != EINVAL && err != ENOSYS && err != ENOTSUP)
    throw_file_error(what_ + ": cannot move the outputs into place", err);
#endif
  // No exchange on this file system: the earlier folder is moved aside, then replaced.
  const fs::path aside = target_.parent_path() / (target_.filename().string() + ".aif-old-" + random_suffix());
  if (::rename(target_.c_str(), aside.c_str()) != 0) {
    const int err = errno;
    throw_file_error(what_ + ": cannot move the earlier outputs aside", err);
  }
  if (::rename(staging_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    ::rename(aside.c_str(), target_.c_str());  // put the earlier ones back
    throw_file_error(what_ + ": cannot move the outputs into place", err);
  }
  committed_ = true;
  fs::remove_all(aside, ec);
}

uint64_t fnv1a64(std::string_view bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : bytes) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

std::string fnv1a64_hex(std::string_view bytes) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(fnv1a64(bytes)));
  return buf;
}

}  // namespace aif
