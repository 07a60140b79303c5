// aif: the hybrid active-inference collect-and-return robot on Bullet.
// Bad input of any kind ends with one line on stderr and exit status 2; any other failure
// (a figure cairo cannot draw, a full disk) with one line and exit status 1, never an uncaught
// exception (which would abort with a core dump and no clear message). Every such line reads
// "aif: <where>: <what>" (a warning "aif: warning: <where>: <what>"), see docs/outputs.md.
// What is written to stdout is checked to the end (flush and close included), so `aif config >
// cfg.yaml` on a full disk, or with stdout closed, fails with one line and status 1.
#include <fcntl.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "aif/nearest_name.hpp"
#include "aif/temp_paths.hpp"
#include "aif/version.hpp"
#include "commands.hpp"

namespace {

// A closed stdout or stderr gets /dev/null in its place, so the next file aif opens cannot get
// fd 1 or 2 and receive the messages meant for them; stdout's is opened read-only, so a write
// to it still fails (EBADF) and the end of main reports it, as it would for the closed one.
bool g_stdout_closed = false;

void hold_closed_standard_streams() {
  if (::fcntl(STDOUT_FILENO, F_GETFD) < 0 && errno == EBADF) {
    g_stdout_closed = true;
    const int fd = ::open("/dev/null", O_RDONLY);
    if (fd >= 0 && fd != STDOUT_FILENO) {
      ::dup2(fd, STDOUT_FILENO);
      ::close(fd);
    }
  }
  if (::fcntl(STDERR_FILENO, F_GETFD) < 0 && errno == EBADF) {
    const int fd = ::open("/dev/null", O_WRONLY);
    if (fd >= 0 && fd != STDERR_FILENO) {
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
  }
}

// Flushes and closes stdout (std::cout shares its buffer: synced with stdio), and turns a
// failure of any write to it into one line and status 1, unless the command failed already.
int finish_standard_output(int status) {
  std::cout.flush();
  errno = 0;
  const bool written = std::fflush(stdout) == 0 && !std::ferror(stdout) && !std::cout.fail();
  int err = errno;
  const bool closed = std::fclose(stdout) == 0;
  if (err == 0) err = errno;
  // The errno of a write that failed inside printf may be gone by now: a closed stdout is
  // known, anything else is said in general.
  if (err == 0 && g_stdout_closed) err = EBADF;
  if ((written && closed) || status != 0) return status;
  std::fprintf(stderr, "aif: standard output: %s\n", err ? std::strerror(err) : "write error");
  return 1;
}

// A word where a subcommand goes that names none: "unknown subcommand", with the nearest one
// (CLI11 would say only "A subcommand is required" or "arguments were not expected").
void check_subcommands(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') return;  // options (and their values) come next
    std::vector<std::string> names;
    for (const CLI::App* sub : at->get_subcommands({})) names.push_back(sub->get_name());
    if (names.empty()) return;
    CLI::App* next = nullptr;
    for (CLI::App* sub : at->get_subcommands({}))
      if (sub->get_name() == word) next = sub;
    if (next == nullptr) {
      std::string known;
      for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
      const std::string command = at == &app ? "" : at->get_name() + ": ";
      throw aif::InputError("command line: " + command + "unknown subcommand \"" + word + "\"" +
                            aif::did_you_mean(word, names) + " (expected one of " + known + ")");
    }
    at = next;
  }
}

int run(int argc, char** argv) {
  CLI::App app{"aif: a hybrid active-inference agent in a 3D (Bullet) physical world"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("aif ") + aif::version() + " (commit " + aif::source_commit() + ")",
                       "print the version and the source commit, and exit");
  std::map<CLI::App*, aif::cli::Action> actions;
  auto add = [&](aif::cli::Action (*reg)(CLI::App&)) {
    const size_t before = app.get_subcommands({}).size();
    aif::cli::Action a = reg(app);
    actions[app.get_subcommands({})[before]] = std::move(a);
  };
  add(aif::cli::register_run);
  add(aif::cli::register_config);
  add(aif::cli::register_scene);
  add(aif::cli::register_bench);
  add(aif::cli::register_soak);
#ifdef AIF_WITH_RENDER
  add(aif::cli::register_view);
  add(aif::cli::register_render);
#endif
  add(aif::cli::register_eval);
  add(aif::cli::register_report);
  add(aif::cli::register_fit);
  add(aif::cli::register_recovery);

  try {
    check_subcommands(app, argc, argv);
  } catch (const aif::InputError& e) {
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ValidationError& e) {
    // A value our checks refused (common.hpp): the message names the option, "--jobs: ...".
    std::fprintf(stderr, "aif: %s\n", aif::printable(e.what()).c_str());
    return 2;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "aif: command line: %s\n", aif::printable(e.what()).c_str());
    return 2;
  }
  try {
    for (auto& [cmd, action] : actions)
      if (cmd->parsed()) return action();
  } catch (const aif::InputError& e) {
    std::fprintf(stderr, "aif: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    // Anything else is a failure of the run, not of the input: one line, status 1 (a message
    // of another kind of exception may hold a file name: printed the same way).
    std::fprintf(stderr, "aif: %s\n", aif::printable(e.what()).c_str());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  hold_closed_standard_streams();
  aif::remove_temp_paths_on_signals();
  // Past the file size limit (ulimit -f) a write fails with EFBIG and is reported in one line,
  // instead of SIGXFSZ ending the process with a core dump.
  std::signal(SIGXFSZ, SIG_IGN);
  return finish_standard_output(run(argc, argv));
}
