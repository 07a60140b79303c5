// The temporary files and folders aif is writing (`<file>.tmp`, `<file>.tmp.log`,
// `<folder>.partial-<pid>/`, `<folder>.aif-tmp-<random>/`), kept in one registry so that a
// SIGINT or SIGTERM removes them before the process ends: no half-written output is left by an
// interrupted command. The registry is a fixed table of paths copied in when registered, so the
// signal handler touches nothing but that table and async-signal-safe calls (unlink, rmdir,
// openat, getdents64, unlinkat); a folder is emptied to a bounded depth first.
#pragma once

#include <signal.h>

#include <string>

namespace aif {

// A registered temporary path, unregistered when it goes out of scope (after the rename that
// puts it in place, or after it is removed). Paths longer than the table's slots, or past its
// 256 slots, are not registered (the handler would only miss them).
class TempPath {
 public:
  TempPath() = default;
  TempPath(const std::string& path, bool folder);
  ~TempPath() { release(); }
  TempPath(TempPath&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }
  TempPath& operator=(TempPath&& other) noexcept;
  TempPath(const TempPath&) = delete;
  TempPath& operator=(const TempPath&) = delete;
  void release();  // the path is no longer ours to remove

 private:
  int slot_ = -1;
};

// A child process writing one of the temporaries (ffmpeg writing a video): on SIGINT or SIGTERM
// it is killed (SIGKILL) and waited for before the paths are removed, so it cannot write them
// again afterwards (ffmpeg rewrites its file when it finishes). Unregistered when released or
// out of scope (once the child has been waited for).
class TempChild {
 public:
  TempChild() = default;
  explicit TempChild(int pid);
  ~TempChild() { release(); }
  TempChild(TempChild&& other) noexcept : slot_(other.slot_) { other.slot_ = -1; }
  TempChild& operator=(TempChild&& other) noexcept;
  TempChild(const TempChild&) = delete;
  TempChild& operator=(const TempChild&) = delete;
  void release();

 private:
  int slot_ = -1;
};

// Around the start of a child process that a TempChild will hold: SIGINT and SIGTERM are
// blocked in this thread, and the handler (on another thread) waits for the window to close,
// so it never misses a child started but not yet registered (such a child would outlive aif
// and write its file again). `mask()` is the signal mask from before, for the child.
class SpawnWindow {
 public:
  SpawnWindow();
  ~SpawnWindow();
  SpawnWindow(const SpawnWindow&) = delete;
  SpawnWindow& operator=(const SpawnWindow&) = delete;
  const sigset_t& mask() const { return old_; }

 private:
  sigset_t old_;
};

// Installs the handler on SIGINT and SIGTERM (where they are at their default disposition, so a
// host that handles them itself, such as Python, keeps its own): it removes every registered path,
// then ends the process by the same signal, as it would have ended without the handler.
void remove_temp_paths_on_signals();

// What the handler does, callable outside it: removes every registered path (for tests).
void remove_registered_temp_paths();

}  // namespace aif
