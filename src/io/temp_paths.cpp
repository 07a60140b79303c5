#include "aif/temp_paths.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>

namespace aif {

namespace {

enum SlotState : int { kFree = 0, kFilling = 1, kLive = 2 };

struct Slot {
  std::atomic<int> state{kFree};
  bool folder = false;
  char path[PATH_MAX];
};

constexpr int kSlots = 256;
Slot g_slots[kSlots];

struct ChildSlot {
  std::atomic<int> pid{0};  // 0: free
};
constexpr int kChildSlots = 16;
ChildSlot g_children[kChildSlots];

// Set by the handler before it looks at the table: a path or child registered by another
// thread meanwhile is then removed (killed) by the thread that registers it. With both sides
// sequentially consistent, each registration is seen by the handler's scan or sees the flag.
std::atomic<bool> g_dying{false};
std::atomic<int> g_spawning{0};  // SpawnWindows open
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler reads the slots' states");

// Folders aif stages are flat or a level or two deep (a run folder's episodes/); deeper
// content is left rather than recursed into without bound on a signal handler's stack.
constexpr int kMaxDepth = 4;

// Empties the folder open as `fd` (entries removed until a pass removes nothing, since
// removing while reading may skip entries); closes `fd`.
void empty_folder(int fd, int depth) {
  alignas(8) char buf[4096];
  for (int pass = 0; pass < 64; ++pass) {
    bool removed = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buf);
      if (n <= 0) break;
      for (long at = 0; at < n;) {
        // struct linux_dirent64: d_ino (8), d_off (8), d_reclen (2), d_type (1), d_name.
        unsigned short reclen;
        std::memcpy(&reclen, buf + at + 16, sizeof reclen);
        const unsigned char type = static_cast<unsigned char>(buf[at + 18]);
        const char* name = buf + at + 19;
        at += reclen;
        if (name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'))) continue;
        if (type == DT_DIR) {
          if (depth >= kMaxDepth) continue;
          const int sub = ::openat(fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
          if (sub >= 0) empty_folder(sub, depth + 1);
          if (::unlinkat(fd, name, AT_REMOVEDIR) == 0) removed = true;
        } else if (::unlinkat(fd, name, 0) == 0) {
          removed = true;
        }
      }
    }
    if (!removed) break;
  }
  ::close(fd);
}

void remove_path(const Slot& s) {
  if (!s.folder) {
    ::unlink(s.path);
    return;
  }
  const int fd = ::open(s.path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd >= 0) empty_folder(fd, 1);
  ::rmdir(s.path);
}

void on_signal(int sig) {
  g_dying.store(true);
  remove_registered_temp_paths();
  // End as the signal would have ended us, at once (the other threads must not go on making
  // files): the default disposition, the signal unblocked in this thread, raised again.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, sig);
  ::sigprocmask(SIG_UNBLOCK, &set, nullptr);
  ::raise(sig);
  ::_exit(128 + sig);  // not reached
}

}  // namespace

TempPath::TempPath(const std::string& path, bool folder) {
  if (path.empty() || path.size() >= PATH_MAX) return;
  for (int i = 0; i < kSlots; ++i) {
    int expected = kFree;
    if (!g_slots[i].state.compare_exchange_strong(expected, kFilling)) continue;
    std::memcpy(g_slots[i].path, path.c_str(), path.size() + 1);
    g_slots[i].folder = folder;
    g_slots[i].state.store(kLive);
    slot_ = i;
    if (g_dying.load()) remove_path(g_slots[i]);  // the handler may have scanned already
    return;
  }
}

TempPath& TempPath::operator=(TempPath&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void TempPath::release() {
  if (slot_ < 0) return;
  g_slots[slot_].state.store(kFree);
  slot_ = -1;
}

TempChild::TempChild(int pid) {
  if (pid <= 0) return;
  for (int i = 0; i < kChildSlots; ++i) {
    int expected = 0;
    if (g_children[i].pid.compare_exchange_strong(expected, pid)) {
      slot_ = i;
      if (g_dying.load()) ::kill(pid, SIGKILL);  // the handler may have scanned already
      return;
    }
  }
}

TempChild& TempChild::operator=(TempChild&& other) noexcept {
  if (this != &other) {
    release();
    slot_ = other.slot_;
    other.slot_ = -1;
  }
  return *this;
}

void TempChild::release() {
  if (slot_ < 0) return;
  g_children[slot_].pid.store(0);
  slot_ = -1;
}

void remove_registered_temp_paths() {
  // A child being started is registered before its window closes: wait for that (at most
  // 2 s, should the window be stuck).
  const struct timespec ms {0, 1000000};
  for (int k = 0; k < 2000 && g_spawning.load() > 0; ++k) ::nanosleep(&ms, nullptr);
  for (ChildSlot& c : g_children) {
    const int pid = c.pid.load();
    if (pid <= 0) continue;
    ::kill(pid, SIGKILL);
    while (::waitpid(pid, nullptr, 0) < 0 && errno == EINTR) {
    }
  }
  for (Slot& s : g_slots)
    if (s.state.load() == kLive) remove_path(s);
}

SpawnWindow::SpawnWindow() {
  sigset_t block;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  ::pthread_sigmask(SIG_BLOCK, &block, &old_);
  g_spawning.fetch_add(1);
}

SpawnWindow::~SpawnWindow() {
  g_spawning.fetch_sub(1);
  ::pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

void remove_temp_paths_on_signals() {
  for (int sig : {SIGINT, SIGTERM}) {
    struct sigaction now {};
    if (::sigaction(sig, nullptr, &now) != 0 || now.sa_handler != SIG_DFL) continue;
    struct sigaction handler {};
    handler.sa_handler = on_signal;
    sigemptyset(&handler.sa_mask);
    // Both signals blocked while one is handled: a second one does not cut the cleaning short.
    sigaddset(&handler.sa_mask, SIGINT);
    sigaddset(&handler.sa_mask, SIGTERM);
    ::sigaction(sig, &handler, nullptr);
  }
}

}  // namespace aif
