#include "render/child_process.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

extern char** environ;

namespace aif::render {

pid_t spawn_program(const std::vector<std::string>& argv, const posix_spawn_file_actions_t* actions,
                    int& error, TempChild* guard) {
  error = EINVAL;
  if (argv.empty()) return -1;
  std::vector<std::string> copy = argv;  // posix_spawn takes char* const*
  std::vector<char*> args;
  for (std::string& a : copy) args.push_back(a.data());
  args.push_back(nullptr);
  pid_t pid = -1;
  const SpawnWindow window;  // until the child is registered
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setsigmask(&attr, &window.mask());  // the child gets the mask from before
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  // posix_spawn, not posix_spawnp: the path is the one found (find_ffmpeg), never searched again.
  error = ::posix_spawn(&pid, copy[0].c_str(), actions, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (error != 0) return -1;
  if (guard) *guard = TempChild(pid);
  return pid;
}

bool program_output(const std::vector<std::string>& argv, std::string& out, size_t limit) {
  out.clear();
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  int error = 0;
  const pid_t pid = spawn_program(argv, &actions, error);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (pid < 0) {
    ::close(fds[0]);
    return false;
  }
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    const size_t room = limit > out.size() ? limit - out.size() : 0;
    out.append(buf, std::min(room, static_cast<size_t>(n)));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

}  // namespace aif::render
