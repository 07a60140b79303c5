// Hostile and clumsy input, class by class, each with variants of its own: outputs replace only
// regular files and leave no temporary behind on SIGINT or SIGTERM; episodes.jsonl keeps whole
// lines when the disk fills; reads refuse what is not a regular file or is too large, without
// blocking; stdout is checked to the end; what the user typed is echoed on one line, escaped
// and cut; values that cannot be honoured are refused; corrupt episode lines and foreign shard
// episodes are bad input. The process class is in render_child_process_test.cpp.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "aif/error.hpp"
#include "aif/eval/summary.hpp"
#include "aif/files.hpp"
#include "aif/nearest_name.hpp"
#include "aif/outputs.hpp"
#include "aif/printable.hpp"
#include "aif/temp_paths.hpp"
#include "cli_fixture.hpp"

namespace aif {
namespace {

namespace fs = std::filesystem;
using aif::testing::CliResult;
using aif::testing::error_of;
using aif::testing::file_names;
using aif::testing::slurp;

int lines_in(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// A socket file at `p` (bound, then closed: the file stays).
void make_socket(const fs::path& p) {
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::strncpy(addr.sun_path, p.c_str(), sizeof addr.sun_path - 1);
  ASSERT_EQ(::bind(s, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0) << p;
  ::close(s);
}

class Hostile : public aif::testing::CliFixture {
 protected:
  Hostile() : CliFixture("aif_hostile_") {}

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  // `aif <args>` with stdout sent where `redirect` says (">/dev/full", ">&-"); stderr captured.
  CliResult run_redirected(const std::string& args, const std::string& redirect) {
    const fs::path err = dir_ / "stderr";
    const std::string cmd = std::string(AIF_CLI_PATH) + " " + args + " " + redirect + " 2>" + err.string();
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.err = slurp(err);
    return r;
  }
  // `aif <args>` started with an argument vector (the arguments reach it exactly as given),
  // stdout and stderr into dir_/printed, `setup` run in the child first; the wait status.
  int run_argv(const std::vector<std::string>& args, const std::function<void()>& setup = {}) {
    std::vector<std::string> all = {AIF_CLI_PATH};
    all.insert(all.end(), args.begin(), args.end());
    const fs::path printed = dir_ / "printed";
    const pid_t pid = ::fork();
    if (pid == 0) {
      const int fd = ::open(printed.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      if (setup) setup();
      std::vector<char*> argv;
      for (const std::string& a : all) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    int status = -1;
    if (pid > 0) ::waitpid(pid, &status, 0);
    return status;
  }
  // A FIFO, a socket, a folder and links to devices: what no output may replace (and whose
  // kind must be the same afterwards).
  std::vector<fs::path> not_regular_files(const std::string& ext) {
    std::vector<fs::path> out = {"/dev/null", "/dev/full"};
    const fs::path fifo = dir_ / ("fifo" + ext), sock = dir_ / ("sock" + ext), folder = dir_ / ("folder" + ext);
    const fs::path to_null = dir_ / ("null" + ext), dangling = dir_ / ("dangling" + ext);
    EXPECT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    make_socket(sock);
    fs::create_directories(folder);
    fs::create_symlink("/dev/null", to_null);
    fs::create_symlink(dir_ / "nothing", dangling);
    out.insert(out.end(), {fifo, sock, folder, to_null, dangling});
    return out;
  }
};

std::string kind_of(const fs::path& p) {
  struct stat st {};
  if (::lstat(p.c_str(), &st) != 0) return "missing";
  return file_kind(st.st_mode);
}

// ---- Writes: one writer, regular files only, checked up front ----

TEST_F(Hostile, OutputsReplaceOnlyRegularFiles) {
  for (const fs::path& target : not_regular_files(".yaml")) {
    const std::string before = kind_of(target);
    const CliResult r = run("scene random --seed 1 --out '" + target.string() + "'");
    EXPECT_EQ(r.status, 2) << target << "\n" << r.err;
    EXPECT_EQ(lines_in(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--out " + target.string()), std::string::npos) << r.err;
    EXPECT_EQ(kind_of(target), before) << target << " was replaced";
    EXPECT_EQ(error_of([&] { AtomicFile f(target.string()); }).empty(), false) << target;
  }
  // A regular file, directly or through a link: replaced (the link kept, its file written).
  const fs::path file = write("room.yaml", "old"), link = dir_ / "link.yaml";
  fs::create_symlink(file, link);
  ASSERT_EQ(run("scene random --seed 1 --out " + link.string()).status, 0);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_NE(slurp(file), "old");
  // A stale temporary of a killed run is replaced; one that is not a regular file is refused.
  write("room.yaml.tmp", "half");
  ASSERT_EQ(run("scene random --seed 2 --out " + file.string()).status, 0);
  EXPECT_FALSE(fs::exists(dir_ / "room.yaml.tmp"));
  ASSERT_EQ(::mkfifo((dir_ / "room.yaml.tmp").c_str(), 0600), 0);
  const CliResult fifo_tmp = run("scene random --seed 3 --out " + file.string());
  EXPECT_EQ(fifo_tmp.status, 2) << fifo_tmp.err;
  EXPECT_NE(fifo_tmp.err.find("is in the way"), std::string::npos) << fifo_tmp.err;
}

// A mount point cannot take a rename: refused before any work (a file bind-mounted, a tmpfs).
TEST_F(Hostile, MountPointsAreRefusedUpFront) {
  const fs::path file = write("target.yaml", "x"), source = write("source.yaml", "y");
  const fs::path folder = dir_ / "mnt";
  fs::create_directories(folder);
  if (::mount(source.c_str(), file.c_str(), nullptr, MS_BIND, nullptr) != 0)
    GTEST_SKIP() << "cannot bind-mount here: " << std::strerror(errno);
  const bool tmpfs = ::mount("tmpfs", folder.c_str(), "tmpfs", 0, "size=1m") == 0;
  EXPECT_TRUE(is_mount_point(file.string()));
  const CliResult r = run("scene random --out " + file.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("is a mount point"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(file), "y");
  if (tmpfs) {
    const CliResult run_out = run("run --max-steps 5 --out " + folder.string());
    EXPECT_EQ(run_out.status, 2) << run_out.err;
    EXPECT_NE(run_out.err.find("is a mount point"), std::string::npos) << run_out.err;
    EXPECT_EQ(run("run --quiet --max-steps 5 --out " + (folder / "inside").string()).status, 0)
        << "a folder in the mount is fine";
    ::umount(folder.c_str());
  }
  ::umount(file.c_str());
  EXPECT_FALSE(is_mount_point(file.string()));
  EXPECT_FALSE(is_mount_point(dir_.string()));
}

// The handler removes what is registered, files and folders with content, on either signal,
// and the process still ends by that signal.
TEST_F(Hostile, SignalsRemoveTheTemporaries) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path file = dir_ / "out.yaml.tmp", log = dir_ / "v.mp4.tmp.log", folder = dir_ / "run.aif-tmp-1";
    const fs::path frames = dir_ / "frames.partial-7", mine = dir_ / "keep.txt";
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      remove_temp_paths_on_signals();
      std::ofstream(file) << "x";
      std::ofstream(log) << "x";
      fs::create_directories(folder / "episodes" / "deeper");
      std::ofstream(folder / "steps.csv") << "x";
      std::ofstream(folder / "episodes" / "a.jsonl") << "x";
      std::ofstream(folder / "episodes" / "deeper" / "b") << "x";
      fs::create_directories(frames);
      for (int k = 0; k < 300; ++k) std::ofstream(frames / ("frame_" + std::to_string(k) + ".png")) << "x";
      std::ofstream(mine) << "not registered";
      TempPath a(file.string(), false), b(log.string(), false), c(folder.string(), true), d(frames.string(), true);
      ::raise(sig);
      ::_exit(3);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    EXPECT_EQ(file_names(dir_), std::vector<std::string>{"keep.txt"}) << "signal " << sig;
    fs::remove(mine);
  }
  // Released paths are not touched.
  const fs::path kept = write("kept.tmp", "x");
  {
    TempPath p(kept.string(), false);
    p.release();
    remove_registered_temp_paths();
  }
  EXPECT_TRUE(fs::exists(kept));
}

// An interrupted command leaves no temporary: `aif run` killed while it writes its outputs is
// caught in its staged folder or before it; `aif render` while it encodes.
TEST_F(Hostile, InterruptedCommandsLeaveNoTemporaries) {
  const fs::path out = dir_ / "render" / "v.mp4";
  fs::create_directories(out.parent_path());
  pid_t pid = 0;
  const std::string cli = AIF_CLI_PATH;
  for (const int sig : {SIGINT, SIGTERM}) {
    std::vector<std::string> args = {cli, "render", "--no-calibrate", "--width", "64", "--height", "64",
                                     "--frames", "100000", "--quiet", "--out", out.string(),
                                     "--frames-dir", (dir_ / "render" / "frames").string()};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    // Wait (without a time limit of ours) until it is writing: the video's temporary exists.
    bool writing = false;
    int status = 0;
    while (!writing) {
      if (::waitpid(pid, &status, WNOHANG) == pid) break;  // ended early (no EGL here)
      writing = fs::exists(out.string() + ".tmp") && fs::exists(dir_ / "render" / ("frames.partial-" + std::to_string(pid)));
      if (!writing) ::usleep(20000);
    }
    if (!writing) GTEST_SKIP() << "aif render ended before writing (no offscreen OpenGL here?)";
    ::kill(pid, sig);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig) << status;
    EXPECT_TRUE(file_names(out.parent_path()).empty()) << "left behind: " << file_names(out.parent_path()).front();
  }
}

// episodes.jsonl holds whole lines only, also when the file may grow no more (RLIMIT_FSIZE, as
// a full disk): the line that does not fit is cut back and reported; lines of every length.
TEST_F(Hostile, AppendedLinesAreWholeWhenTheDiskFills) {
  for (const rlim_t limit : {rlim_t{1000}, rlim_t{4096}, rlim_t{777}}) {
    const fs::path file = dir_ / ("episodes-" + std::to_string(limit) + ".jsonl");
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::signal(SIGXFSZ, SIG_IGN);
      const rlimit rl{limit, limit};
      ::setrlimit(RLIMIT_FSIZE, &rl);
      const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      for (int k = 1;; ++k) {
        try {
          append_whole_line(fd, std::string(static_cast<size_t>(k * 37 % 300), 'x') + "\n", file.string());
        } catch (const IoError& e) {
          ::_exit(std::string(e.what()).find("write failed: File too large") != std::string::npos ? 0 : 4);
        } catch (...) {
          ::_exit(5);
        }
      }
    }
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;
    const std::string text = slurp(file);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << "a cut line at the end";
    EXPECT_LE(text.size(), limit);
    EXPECT_GT(text.size() + 300, limit) << "stopped early";
  }
}

// The same through aif eval under a file size limit of 32 KiB (its config.yaml takes 22 kB, each
// episode line about 0.5 kB): exit 1, one line, whole lines.
TEST_F(Hostile, EvalUnderAFileSizeLimitKeepsWholeLines) {
  const fs::path out = dir_ / "ev";
  const rlim_t limit = 32 * 1024;
  const int status = run_argv({"eval", "--quiet", "--episodes", "100", "--max-steps", "1", "--out", out.string()},
                              [&] {
                                const rlimit rl{limit, limit};
                                ::setrlimit(RLIMIT_FSIZE, &rl);
                              });
  ASSERT_TRUE(WIFEXITED(status)) << status;
  EXPECT_EQ(WEXITSTATUS(status), 1) << slurp(dir_ / "printed");
  const std::string err = slurp(dir_ / "printed");
  EXPECT_EQ(lines_in(err), 1) << err;
  EXPECT_NE(err.find("episodes.jsonl: write failed: File too large"), std::string::npos) << err;
  const std::string text = slurp(out / "episodes.jsonl");
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_LE(text.size(), limit);
  EXPECT_GT(text.size() + 1000, limit);
}

// ---- Reads: one bounded reader ----

TEST_F(Hostile, ReadsRefuseWhatIsNotARegularFileWithoutBlocking) {
  const std::vector<fs::path> odd = not_regular_files(".yaml");
  std::vector<fs::path> inputs = {"/dev/zero", "/dev/urandom", "/dev/null"};
  inputs.insert(inputs.end(), odd.begin() + 2, odd.end());
  const fs::path to_zero = dir_ / "zero.yaml";
  fs::create_symlink("/dev/zero", to_zero);
  inputs.push_back(to_zero);
  for (const fs::path& p : inputs) {
    EXPECT_FALSE(error_of([&] { read_file(p.string()); }).empty()) << p;
    for (const std::string& args : {"scene check " + p.string(), "config --config " + p.string(),
                                    "run --quiet --scene " + p.string() + " --out " + (dir_ / "r").string()}) {
      const CliResult r = run(args);
      EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
      EXPECT_EQ(lines_in(r.err), 1) << r.err;
      EXPECT_EQ(r.err.find("aif: " + p.string() + ": "), 0u) << r.err;
    }
  }
  EXPECT_FALSE(fs::exists(dir_ / "r"));
  // Sizes: the limit itself is read, one byte more is refused before reading.
  const fs::path big = write("big.yaml", std::string(1000, '#'));
  EXPECT_EQ(read_file(big.string(), 1000).size(), 1000u);
  EXPECT_EQ(error_of([&] { read_file(big.string(), 999); }), big.string() + ": is 1000 bytes, more than the 999 bytes this file may hold");
  const fs::path huge = dir_ / "huge.yaml";
  std::ofstream(huge, std::ios::binary).close();
  fs::resize_file(huge, kInputFileLimit + 1);  // sparse: costs no disk
  const CliResult r = run("scene check " + huge.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("more than the 4 MiB this file may hold"), std::string::npos) << r.err;
  EXPECT_EQ(byte_size_text(kEpisodesFileLimit), "1 GiB");
}

// aif report over an episodes.jsonl that is a link to /dev/zero, a FIFO, or too large.
TEST_F(Hostile, ReportReadsBounded) {
  const fs::path run_dir = dir_ / "ev";
  ASSERT_EQ(run("eval --quiet --episodes 1 --max-steps 1 --out " + run_dir.string()).status, 0);
  const fs::path episodes = run_dir / "episodes.jsonl";
  fs::remove(episodes);
  fs::create_symlink("/dev/zero", episodes);
  CliResult r = run("report " + run_dir.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("episodes.jsonl: is a character device, not a regular file"), std::string::npos) << r.err;
  fs::remove(episodes);
  ASSERT_EQ(::mkfifo(episodes.c_str(), 0600), 0);
  r = run("report " + run_dir.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("is a FIFO"), std::string::npos) << r.err;
}

// ---- Standard output: checked to the end ----

TEST_F(Hostile, FullOrClosedStandardOutputFails) {
  const fs::path scene = write("room.yaml", "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n");
  const fs::path ev = dir_ / "ev";
  ASSERT_EQ(run("eval --quiet --episodes 1 --max-steps 1 --out " + ev.string()).status, 0);
  const std::vector<std::string> printing = {
      "config", "config --preset navigator", "scene default", "scene random --seed 4", "scene check " + scene.string(),
      "report " + ev.string(), "--version", "--help", "run --help", "run --max-steps 3 --out " + (dir_ / "r").string()};
  for (const std::string& args : printing) {
    for (const std::string& redirect : {">/dev/full", ">&-"}) {
      const CliResult r = run_redirected(args, redirect);
      EXPECT_EQ(r.status, 1) << args << " " << redirect << "\n" << r.err;
      EXPECT_EQ(lines_in(r.err), 1) << args << " " << redirect << "\n" << r.err;
      EXPECT_NE(r.err.find("aif: standard output: "), std::string::npos) << args << " " << redirect << "\n" << r.err;
    }
  }
  // Nothing printed, nothing to fail: a closed stdout is fine for a quiet command.
  EXPECT_EQ(run_redirected("scene random --out " + (dir_ / "x.yaml").string(), ">&-").status, 0);
  // Bad input stays bad input (2), whatever stdout is.
  EXPECT_EQ(run_redirected("config --set no.such=1", ">/dev/full").status, 2);
}

// ---- Messages: what the user typed, escaped, on one line, cut ----

TEST(Printable, EscapesControlsKeepsUtf8AndCuts) {
  EXPECT_EQ(printable("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(printable("\x1b[2J\x7f"), "\\x1b[2J\\x7f");
  EXPECT_EQ(printable(std::string("x\0y", 3)), "x\\x00y");
  EXPECT_EQ(printable("é → ü 日本 🙂"), "é → ü 日本 🙂");
  EXPECT_EQ(printable("\xc2\x9b" "31m"), "\\xc2\\x9b31m") << "C1 CSI is a terminal control";
  EXPECT_EQ(printable("\xff\xc3"), "\\xff\\xc3") << "not UTF-8 (a cut sequence)";
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80") << "a surrogate";
  EXPECT_EQ(printable("\xc0\xaf"), "\\xc0\\xaf") << "an overlong '/'";
  const std::string big = "head:" + std::string(5'000'000, 'v') + "\n:tail";
  const std::string cut = printable(big);
  EXPECT_LE(cut.size(), kMessageLimit + 5);
  EXPECT_EQ(cut.rfind("head:", 0), 0u);
  EXPECT_EQ(cut.substr(cut.size() - 7), "\\n:tail");
  EXPECT_NE(cut.find(" … "), std::string::npos);
  // Never cut inside an escape or a UTF-8 character.
  for (const std::string unit : {std::string("\x1b"), std::string("é"), std::string("日")}) {
    std::string s;
    for (int k = 0; k < 2000; ++k) s += unit;
    const std::string c = printable(s);
    const std::string printed = printable(unit);
    const size_t at = c.find(" … ");
    ASSERT_NE(at, std::string::npos);
    EXPECT_EQ(at % printed.size(), 0u) << unit;
    EXPECT_EQ((c.size() - at - std::string(" … ").size()) % printed.size(), 0u) << unit;
  }
  // The error types print through it.
  EXPECT_EQ(std::string(InputError("k\x1b[31m: v\nw").what()), "k\\x1b[31m: v\\nw");
  EXPECT_EQ(std::string(IoError(std::string("nul\0here", 8)).what()), "nul\\x00here");
}

TEST_F(Hostile, EchoesAreOneEscapedLine) {
  struct Key {
    std::string yaml, raw;  // as a YAML double-quoted key, as typed on the command line
  };
  const Key keys[] = {{"a\\nb", "a\nb"},         {"x\\e[31m", "x\x1b[31m"}, {"del\\x7f", "del\x7f"},
                      {"tab\\tkey", "tab\tkey"}, {"cr\\rkey", "cr\rkey"},    {"ünïcode", "ünïcode"}};
  for (const Key& key : keys) {
    const fs::path cfg = write("c.yaml", "\"" + key.yaml + "\": 1\n");
    for (const std::string& args : {"config --config " + cfg.string(), "config --set '" + key.raw + "=1'"}) {
      const CliResult r = run(args);
      EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
      EXPECT_EQ(lines_in(r.err), 1) << r.err;
      for (const char c : r.err.substr(0, r.err.size() - 1))
        EXPECT_FALSE(static_cast<unsigned char>(c) < 0x20 || c == 0x7f) << "a control character in " << r.err;
      if (key.raw == "ünïcode") EXPECT_NE(r.err.find("ünïcode"), std::string::npos) << r.err;
    }
  }
  const fs::path nul = write("nul.yaml", "\"a\\0b\": 1\n");
  const CliResult r = run("config --config " + nul.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a\\x00b"), std::string::npos) << r.err;
  // Long values: one line, cut, the key and the end of the message kept (3 MB in a file, within
  // the 4 MiB a config may hold; 100 kB on the command line, about the most one argument takes).
  const fs::path big = write("big.yaml", "voices:\n  goal:\n    weight: \"" + std::string(3'000'000, '9') + "\"\n");
  for (const std::string& args : {"config --config " + big.string(),
                                  "config --set voices.goal.weight=" + std::string(100'000, 'x')}) {
    const CliResult b = run(args);
    EXPECT_EQ(b.status, 2);
    EXPECT_EQ(lines_in(b.err), 1);
    EXPECT_LT(b.err.size(), 1100u);
    EXPECT_NE(b.err.find("voices.goal.weight"), std::string::npos) << b.err;
    EXPECT_NE(b.err.find(" … "), std::string::npos) << b.err;
  }
}

// A label cannot add rows or columns to the Markdown tables of aif eval and report.md.
TEST_F(Hostile, LabelsStayInTheirCell) {
  const fs::path ev = dir_ / "ev", printed = dir_ / "printed";
  for (const std::string label : {"x\n| injected | row |\x1b[2J", "a|b", "\r|---|"}) {
    fs::remove_all(ev);
    // Started with an argument vector: the label reaches aif exactly as written here.
    const int status = run_argv({"eval", "--episodes", "1", "--max-steps", "1", "--label", label, "--out",
                                 ev.string()});
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(printed);
    ASSERT_EQ(run("report " + ev.string() + " --no-plots --out " + (dir_ / "rep").string()).status, 0);
    const std::string cell = eval::markdown_cell(label);
    EXPECT_EQ(cell.find_first_of("\n\r\x1b"), std::string::npos) << cell;
    for (const std::string& text : {slurp(printed), slurp(dir_ / "rep" / "report.md")}) {
      EXPECT_EQ(text.find("\n| injected"), std::string::npos) << text;
      EXPECT_EQ(text.find('\x1b'), std::string::npos) << text;
      EXPECT_EQ(text.find('\r'), std::string::npos) << text;
      EXPECT_NE(text.find("| " + cell + " |"), std::string::npos) << text;
      // Every table row has as many cells as its header.
      std::istringstream lines(text);
      std::string line;
      size_t columns = 0;
      while (std::getline(lines, line)) {
        if (line.rfind("|", 0) != 0) {
          columns = 0;
          continue;
        }
        size_t bars = 0;
        for (size_t k = 0; k < line.size(); ++k)
          if (line[k] == '|' && (k == 0 || line[k - 1] != '\\')) ++bars;
        if (columns == 0) columns = bars;
        EXPECT_EQ(bars, columns) << line;
      }
    }
  }
  EXPECT_EQ(eval::markdown_cell("x\n| injected | row |\x1b[2J"), "x\\n\\| injected \\| row \\|\\x1b[2J");
}

// ---- Values that cannot be honoured ----

TEST(NearestName, EditDistanceAndSuggestions) {
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("wieght", "weight"), 1u) << "a swap is one edit";
  EXPECT_EQ(edit_distance("ca", "abc"), 3u) << "optimal string alignment, not full Damerau";
  const std::vector<std::string> known = {"run", "config", "scene", "report", "render"};
  EXPECT_EQ(nearest_name("rnu", known), "run");
  EXPECT_EQ(nearest_name("confg", known), "config");
  EXPECT_EQ(nearest_name("reprot", known), "report");
  EXPECT_EQ(nearest_name("x", known), "");
  EXPECT_EQ(nearest_name("nosuch", known), "");
  EXPECT_EQ(did_you_mean("scen", known), "; did you mean scene?");
}

TEST_F(Hostile, ValuesThatCannotBeHonouredAreRefused) {
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"run --set map.cell_size=1e-12", "map.cell_size: 1e-12 m cells in the 6 x 6 m room make 6000000000000 x"},
      {"run --set map.cell_size=1e-6", "more than 4096 a side"},
      {"run --set map.cell_size=0.001", "6000 x 6000 cells, more than 4096 a side"},
      {"run --set map.cell_size=0.0025", "2400 x 2400 cells, which would need about 1.4 GiB"},
      {"run --set map.cells=4096", "map.cells: 4096 x 4096 cells, which would need about 4.0 GiB"},
      {"run --set map.cells=2049", "more than the 1 GiB an episode may take"},
      {"config --preset ''", "--preset: unknown preset \"\""},
      {"config --preset navigatr", "unknown preset; did you mean navigator?"},
      {"nosuch", "aif: command line: unknown subcommand \"nosuch\" (expected one of run, "},
      {"rnu", "unknown subcommand \"rnu\"; did you mean run?"},
      {"scene rondom", "aif: command line: scene: unknown subcommand \"rondom\"; did you mean random?"},
      {"config --set voices.goal.wieght=1", "voices.goal.wieght: unknown key (`aif config` lists them all); did you mean voices.goal.weight?"},
      {"config --set plant.a_vv=1", "did you mean plant.a_v?"},
  };
  for (const Case& c : cases) {
    const std::string args = c.args.rfind("run", 0) == 0 ? c.args + " --out " + (dir_ / "out").string() : c.args;
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(lines_in(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "out"));
  // The same helper names the nearest key of a scene.
  const fs::path typo = write("typo.yaml", "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\nobstalces: []\n");
  const CliResult t = run("scene check " + typo.string());
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("obstalces: unknown key; did you mean obstacles? (expected "), std::string::npos) << t.err;
  // Within the bounds: 2048 cells a side is the budget exactly, 0.003 m cells in 6 m are 2000.
  for (const std::string& ok : {"scene check --set map.cells=2048", "scene check --set map.cell_size=0.003"}) {
    const fs::path scene = write("ok.yaml", "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n");
    const CliResult r = run(ok + " " + scene.string());
    EXPECT_EQ(r.status, 0) << ok << "\n" << r.err;
  }
}

TEST_F(Hostile, SecondYamlDocumentsAreRefused) {
  const std::string scene = "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n";
  for (const std::string& second : {"---\nroom: {width: 9, height: 9}\n", "--- \n", "...\n---\n{}\n"}) {
    const fs::path s = write("two.yaml", scene + second), c = write("two_config.yaml", "world:\n  dt: 0.05\n" + second);
    for (const std::string& args : {"scene check " + s.string(), "config --config " + c.string()}) {
      const CliResult r = run(args);
      EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
      EXPECT_NE(r.err.find("YAML documents (separated by ---); expected one"), std::string::npos) << r.err;
    }
  }
  // One document, with its optional markers, is fine.
  const fs::path one = write("one.yaml", "---\n" + scene + "...\n");
  EXPECT_EQ(run("scene check " + one.string()).status, 0);
}

// yaml-cpp 0.7 loops for ever (and fills the memory) on a token that cannot start a node; each
// such stream is malformed, with the place of the token, and is read in bounded time and memory.
TEST_F(Hostile, TokensThatStallTheYamlParserAreMalformed) {
  const std::string scene = "room: {width: 6, height: 6}\nhome: [0.8, 0.8]\nobject: [4.8, 4.8]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {",", "line 1, column 1: unexpected ','"},
      {"!tag,", "line 1, column 5: unexpected ','"},
      {"&anchor ,", "line 1, column 9: unexpected ','"},
      {"!res:,\nret:\n%  forward", "line 1, column 6: unexpected ','"},
      {scene + ",\n", "line 4, column 1: "},  // yaml-cpp finds this one itself
      {"---\n,\n", "line 2, column 1: unexpected ','"},
  };
  for (const auto& [text, where] : cases) {
    const fs::path s = write("stall.yaml", text), c = write("stall_config.yaml", text);
    for (const std::string& args : {"scene check " + s.string(), "config --config " + c.string()}) {
      const CliResult r = run(args);
      EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
      EXPECT_NE(r.err.find("malformed YAML at " + where), std::string::npos) << text << "\n" << r.err;
    }
  }
}

// ---- Reports and shards ----

TEST_F(Hostile, CorruptNumbersAndForeignShardsAreBadInput) {
  const fs::path ev = dir_ / "ev";
  ASSERT_EQ(run("eval --quiet --episodes 2 --max-steps 1 --out " + ev.string()).status, 0);
  const std::string good = slurp(ev / "episodes.jsonl");
  const std::string first = good.substr(0, good.find('\n') + 1);
  for (const std::string& number : {"1e999", "-1e999", "1e400", "123456789e999999"}) {
    std::string line = first;
    const size_t at = line.find("\"path_length_m\":");
    ASSERT_NE(at, std::string::npos);
    const size_t value = at + std::string("\"path_length_m\":").size();
    line.replace(value, line.find_first_of(",}", value) - value, number);
    std::ofstream(ev / "episodes.jsonl", std::ios::binary) << line;
    for (const std::string& args : {"report " + ev.string(), "eval --quiet --resume --episodes 2 --max-steps 1 --out " + ev.string()}) {
      const CliResult r = run(args);
      EXPECT_EQ(r.status, 2) << number << " " << args << "\n" << r.err;
      EXPECT_EQ(r.err, "aif: " + (ev / "episodes.jsonl").string() + ":1: a number out of range (the file is corrupt)\n")
          << number;
    }
  }
  // Shard 1/2 holds episodes 0, 2, ...: an episode 1 copied in is refused by report and --resume.
  const fs::path sh = dir_ / "shard";
  ASSERT_EQ(run("eval --quiet --episodes 4 --max-steps 1 --shard 1/2 --out " + sh.string()).status, 0);
  const fs::path other = dir_ / "other";
  ASSERT_EQ(run("eval --quiet --episodes 4 --max-steps 1 --shard 2/2 --out " + other.string()).status, 0);
  // The lines come in the order the episodes finished: take episode 1's by its index.
  const std::string foreign = slurp(other / "episodes.jsonl");
  const size_t line_of_1 = foreign.find("{\"index\":1,");
  ASSERT_NE(line_of_1, std::string::npos) << foreign;
  std::ofstream(sh / "episodes.jsonl", std::ios::app | std::ios::binary)
      << foreign.substr(line_of_1, foreign.find('\n', line_of_1) + 1 - line_of_1);
  for (const std::string& args : {"report " + sh.string(), "eval --quiet --resume --episodes 4 --max-steps 1 --shard 1/2 --out " + sh.string()}) {
    const CliResult r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("episodes.jsonl: episode 1 does not belong to this run's shard"), std::string::npos) << r.err;
  }
  // The two shards side by side merge.
  EXPECT_EQ(run("report " + other.string()).status, 0);
}

}  // namespace
}  // namespace aif
