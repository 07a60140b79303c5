#include "aif/files.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>
#include <sys/types.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>
#include <system_error>

#include "aif/error.hpp"

namespace aif {

namespace fs = std::filesystem;

std::string file_kind(unsigned mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a regular file";
}

std::FILE* open_temp_file(const std::string& tmp, const std::string& what) {
  struct stat st {};
  if (::lstat(tmp.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      throw InputError(what + ": " + tmp + " is in the way (" + file_kind(st.st_mode) +
                       ", where the output is written before it is renamed into place)");
    ::unlink(tmp.c_str());
  }
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd < 0) {
    const int err = errno;
    throw_file_error(what + ": cannot write", err);
  }
  std::FILE* f = ::fdopen(fd, "wb");
  if (!f) {
    const int err = errno;
    ::close(fd);
    ::unlink(tmp.c_str());
    throw_file_error(what + ": cannot write", err);
  }
  return f;
}

void append_whole_line(int fd, std::string_view line, const std::string& what) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    throw_file_error(what + ": write failed", err);
  }
  ssize_t w = 0;
  do {
    w = ::write(fd, line.data(), line.size());
  } while (w < 0 && errno == EINTR);
  if (w == static_cast<ssize_t>(line.size())) return;
  int err = w < 0 ? errno : ENOSPC;
  if (w > 0) {
    // Part of the line went in: the file size limit (RLIMIT_FSIZE) or a full disk stopped it.
    struct rlimit limit {};
    if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
        static_cast<rlim_t>(st.st_size + w) >= limit.rlim_cur)
      err = EFBIG;
    if (::ftruncate(fd, st.st_size) != 0)
      throw IoError(what + ": write failed: " + std::strerror(err) + ", and the part written cannot be cut off: " +
                    std::strerror(errno));
  }
  if (w == 0) throw IoError(what + ": write failed: nothing written");
  throw_file_error(what + ": write failed", err);
}

std::string byte_size_text(size_t bytes) {
  if (bytes >= (size_t{1} << 30) && bytes % (size_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (size_t{1} << 20) && bytes % (size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (size_t{1} << 10) && bytes % (size_t{1} << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

namespace {

// Closes the descriptor on every way out of read_file.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string too_large(const std::string& path, const std::string& size, size_t limit) {
  return path + ": is " + size + ", more than the " + byte_size_text(limit) + " this file may hold";
}

}  // namespace

std::string read_file(const std::string& path, size_t limit) {
  // O_NONBLOCK: opening a FIFO with no writer would wait for one for ever; it is cleared once
  // fstat has shown a regular file.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    if (errno == EISDIR) throw InputError(path + ": cannot open file (a directory)");
    throw InputError(path + ": cannot open file");
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) throw InputError(path + ": cannot read file");
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": cannot open file (a directory)");
  if (!S_ISREG(st.st_mode)) throw InputError(path + ": is " + file_kind(st.st_mode) + ", not a regular file");
  if (static_cast<uint64_t>(st.st_size) > limit) throw InputError(too_large(path, std::to_string(st.st_size) + " bytes", limit));
  const int flags = ::fcntl(file.fd, F_GETFL);
  if (flags < 0 || ::fcntl(file.fd, F_SETFL, flags & ~O_NONBLOCK) != 0) throw InputError(path + ": cannot read file");
  // Read to the end rather than to st_size: a file may grow while read (or, in /proc, tell 0).
  std::string text;
  text.reserve(static_cast<size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": cannot read file");
    if (n == 0) break;
    if (text.size() + static_cast<size_t>(n) > limit)
      throw InputError(path + ": grew past the " + byte_size_text(limit) + " this file may hold while it was read");
    text.append(buf, static_cast<size_t>(n));
  }
  return text;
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

// The mount a path is on: statx's mount id, or (before Linux 5.8) the device.
bool mount_of(const std::string& path, uint64_t& mount, bool& is_id) {
#if defined(STATX_MNT_ID)
  struct statx sx {};
  if (::statx(AT_FDCWD, path.c_str(), 0, STATX_MNT_ID, &sx) == 0 && (sx.stx_mask & STATX_MNT_ID)) {
    mount = sx.stx_mnt_id;
    is_id = true;
    return true;
  }
#endif
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return false;
  mount = st.st_dev;
  is_id = false;
  return true;
}

}  // namespace

bool is_output_named(const std::filesystem::directory_entry& entry, std::initializer_list<std::string_view> names) {
  std::error_code ec;
  if (!entry.is_regular_file(ec) || entry.is_symlink(ec)) return false;
  std::string name = entry.path().filename().string();
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) name.resize(name.size() - 4);
  return std::find(names.begin(), names.end(), name) != names.end();
}

bool is_mount_point(const std::string& path) {
  fs::path p = fs::absolute(fs::path(path)).lexically_normal();
  if (!p.has_filename() && p.has_parent_path()) p = p.parent_path();
  if (p == p.root_path()) return true;
  uint64_t here = 0, above = 0;
  bool here_id = false, above_id = false;
  if (!mount_of(p.string(), here, here_id) || !mount_of(p.parent_path().string(), above, above_id)) return false;
  if (here_id != above_id) return false;
  return here != above;
}

std::string check_output_file(const std::string& path, const std::string& what) {
  if (path.empty()) throw InputError(what + ": expected a file name, got \"\"");
  std::string target = path;
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
    std::error_code ec;
    const fs::path to = fs::canonical(path, ec);
    if (ec) throw InputError(what + ": is a symbolic link to nothing");
    target = to.string();
  }
  const fs::path parent = fs::path(target).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  if (::stat(target.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      throw InputError(what + ": is " + file_kind(st.st_mode) +
                       ", not a regular file (an output is written beside it and renamed over it, "
                       "so only a regular file is replaced)");
    if (is_mount_point(target))
      throw InputError(what + ": is a mount point, which cannot be replaced by a rename");
  } else if (errno != ENOENT) {
    const int err = errno;
    throw_file_error(what, err);
  }
  if (::stat(folder.c_str(), &st) != 0) {
    const int err = errno;
    throw_file_error(what + ": cannot write into the folder " + folder, err);
  }
  if (!S_ISDIR(st.st_mode)) throw InputError(what + ": " + folder + " is not a folder");
  if (::access(folder.c_str(), W_OK) != 0)
    throw InputError(what + ": the folder " + folder + " is not writable (the output is written beside "
                     "its name and renamed into place)");
  return target;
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
    if (is_mount_point(t.string()))
      throw InputError(where + ": is a mount point, which cannot be replaced by a rename; name a folder in it");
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
      temp_ = TempPath(staging_, true);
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
  temp_.release();
  // Only the folders this made, and only while empty.
  for (auto it = made_.rbegin(); it != made_.rend(); ++it) fs::remove(*it, ec);
  made_.clear();
}

void StagedFolder::commit() {
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(target_, ec))) {
    if (::rename(staging_.c_str(), target_.c_str()) == 0) {
      committed_ = true;
      temp_.release();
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
    temp_.release();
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
  temp_.release();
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
