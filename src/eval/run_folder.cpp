// The run folder's protocol (see run_folder.hpp).
#include "run_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>
#include <string_view>
#include <system_error>

#include "aif/config_io.hpp"
#include "aif/error.hpp"
#include "aif/files.hpp"
#include "aif/outputs.hpp"
#include "warning.hpp"

namespace aif::eval {

namespace fs = std::filesystem;

namespace {

// The files of a run folder (and the "<name>.tmp" of one being written).
bool is_eval_output(const fs::directory_entry& e) {
  std::error_code ec;
  if (!e.is_regular_file(ec) || e.is_symlink(ec)) return false;
  std::string name = e.path().filename().string();
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) name.resize(name.size() - 4);
  return name == "run.json" || name == "config.yaml" || name == "episodes.jsonl" || name == "summary.json";
}

void put_atomic(const fs::path& p, const std::string& text) {
  AtomicFile f(p.string());
  f.write(text);
  f.commit();
}

// The first key whose value differs between two run identities ("" when equal), the
// informational "paths" aside.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  const nlohmann::json x = comparable_identity(a), y = comparable_identity(b);
  for (auto it = x.begin(); it != x.end(); ++it)
    if (!y.contains(it.key()) || y[it.key()] != it.value()) return it.key();
  for (auto it = y.begin(); it != y.end(); ++it)
    if (!x.contains(it.key())) return it.key();
  return "";
}

EpisodeLines parse_episode_lines(const std::string& text, const std::string& path) {
  EpisodeLines out;
  out.size = text.size();
  out.complete = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  size_t begin = 0;
  int line = 0;
  while (begin < out.complete) {
    const size_t end = text.find('\n', begin);
    ++line;
    const std::string_view row(text.data() + begin, end - begin);
    begin = end + 1;
    if (row.empty()) continue;
    const std::string where = path + ":" + std::to_string(line);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(row);
    } catch (const nlohmann::json::parse_error&) {
      throw InputError(where + ": not a JSON object (the file is corrupt)");
    } catch (const nlohmann::json::exception&) {  // a number past a double's range (1e999)
      throw InputError(where + ": a number out of range (the file is corrupt)");
    }
    out.episodes.push_back(metrics_from_json(j, where));
  }
  return out;
}

void cut_partial_line(const std::string& path, const EpisodeLines& lines) {
  if (lines.complete == lines.size) return;
  // A run killed in the middle of a line: drop the fragment so appending starts clean.
  if (::truncate(path.c_str(), static_cast<off_t>(lines.complete)) != 0) {
    const int err = errno;
    throw_file_error(path + ": cannot cut off the partial last line", err);
  }
}

}  // namespace

void lock_run_file(int fd, const std::string& path, const EvalOptions& options) {
  for (;;) {
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return;
    if (errno == EINTR) continue;
    if (errno == EWOULDBLOCK)
      throw InputError("--out " + options.out + ": another aif eval is writing to this folder");
    warn(options, path + ": cannot lock (" + std::strerror(errno) +
                      "); make sure no other aif eval writes to this folder");
    return;
  }
}

RunFolder::RunFolder(const EvalOptions& options, const nlohmann::ordered_json& identity)
    : options_(options), identity_(identity), dir_(options.out) {
  run_path_ = dir_ / "run.json";
  episodes_path_ = dir_ / "episodes.jsonl";
  episodes_file_ = episodes_path_.string();

  // Everything that can be refused is checked before anything is written.
  std::error_code ec;
  if (fs::exists(dir_, ec) && !fs::is_directory(dir_, ec))
    throw InputError("--out " + options.out + ": exists and is not a folder");

  // One writer per folder (a second `aif eval --resume` on it would run episodes twice). An
  // existing episodes.jsonl is locked before it is read, so that no other run can append
  // between the read and this run's first line. Opening it so writes nothing.
  if (fs::exists(episodes_path_, ec)) {
    episodes_.fd = ::open(episodes_path_.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (episodes_.fd < 0) {
      const int err = errno;
      throw_file_error(episodes_file_ + ": cannot write", err);
    }
    lock_run_file(episodes_.fd, episodes_file_, options);
  }
  found_ = episodes_.fd >= 0 ? parse_episode_lines(read_file(episodes_file_, kEpisodesFileLimit), episodes_file_) : EpisodeLines{};
  has_episodes_ = found_.size > 0;
  has_run_ = fs::exists(run_path_, ec);
  if (has_episodes_ && !options.resume) {
    throw InputError("--out " + options.out +
                     ": already holds episodes.jsonl; pass --resume to continue that run or choose another folder");
  }
  if (has_run_ && options.resume) {
    nlohmann::json before;
    try {
      before = nlohmann::json::parse(read_file(run_path_.string()));
    } catch (const nlohmann::json::exception&) {  // not JSON, or a number past a double's range
      throw InputError(run_path_.string() + ": not JSON (the folder is not an aif eval run)");
    }
    if (!before.is_object()) throw InputError(run_path_.string() + ": not an aif eval run.json (not an object)");
    const std::string key = first_difference(nlohmann::json(identity), before);
    if (!key.empty()) {
      throw InputError("--resume " + options.out + ": " + key +
                       " differs from the run in the folder (run.json); resume with the same options");
    }
  } else if (has_episodes_) {
    throw InputError("--resume " + options.out + ": episodes.jsonl without run.json; not an aif eval run");
  }
}

RunFolder::CloseOnExit::~CloseOnExit() {
  if (fd >= 0) ::close(fd);
}

RunFolder::~RunFolder() { undo_fresh(); }

void RunFolder::undo_fresh() {
  if (!began_ || !fresh_ || wrote_episode_ || std::uncaught_exceptions() == 0) return;
  std::error_code ec;
  for (const char* name : {"episodes.jsonl", "run.json", "config.yaml", "summary.json"})
    fs::remove(dir_ / name, ec);
  if (made_dir_) fs::remove(dir_, ec);  // only if empty
}

void RunFolder::begin(const Config& config) {
  std::error_code ec;
  // A new run goes into a new or empty folder, or one of an earlier run without episodes:
  // never beside other files (whose summary.json it would remove).
  fresh_ = !has_episodes_ && !(has_run_ && options_.resume);
  if (fresh_ && fs::is_directory(dir_, ec)) {
    for (const fs::directory_entry& e : list_folder(dir_.string())) {
      if (is_eval_output(e)) continue;
      throw InputError("--out " + options_.out + ": holds " + e.path().filename().string() +
                       ", which is not a file aif eval writes; name a new or empty folder");
    }
  }

  // From here on files are written. A new run that fails before its first episode (a full
  // disk, no worker thread) takes them away again, and the folder if it made it; once an
  // episode is in episodes.jsonl the folder stays, for --resume.
  made_dir_ = !fs::exists(dir_, ec);
  began_ = true;

  fs::create_directories(dir_, ec);
  if (ec) throw_file_error("--out " + options_.out + ": cannot create the output folder", ec.value());
  if (!fs::is_directory(dir_)) throw InputError("--out " + options_.out + ": cannot create the output folder");
  if (episodes_.fd < 0) {
    episodes_.fd = ::open(episodes_path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (episodes_.fd < 0) {
      const int err = errno;
      throw_file_error(episodes_file_ + ": cannot write", err);
    }
    lock_run_file(episodes_.fd, episodes_file_, options_);
    // Another run may have created it since the check above and finished.
    struct stat st {};
    if (::fstat(episodes_.fd, &st) == 0 && st.st_size > 0)
      throw InputError("--out " + options_.out + ": another aif eval wrote to this folder meanwhile");
  }
  cut_partial_line(episodes_file_, found_);
  if (!has_run_ || !options_.resume) {
    put_atomic(run_path_, identity_.dump(2) + "\n");
    put_atomic(dir_ / "config.yaml", config_to_yaml(config));
  }
  // A summary from before would not match the episodes once more are appended.
  fs::remove(dir_ / "summary.json", ec);
}

void RunFolder::append(const std::string& line) {
  // Whole lines only, also when the disk fills (exit 1: a failure of the system).
  append_whole_line(episodes_.fd, line, episodes_file_);
  wrote_episode_ = true;
}

void RunFolder::write_summary(const nlohmann::ordered_json& summary) {
  put_atomic(dir_ / "summary.json", summary.dump(2) + "\n");
}

std::vector<EpisodeMetrics> read_episodes(const std::string& path, bool truncate_partial) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  EpisodeLines lines = parse_episode_lines(read_file(path, kEpisodesFileLimit), path);
  if (truncate_partial) cut_partial_line(path, lines);
  return std::move(lines.episodes);
}

}  // namespace aif::eval
