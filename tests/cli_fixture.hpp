// What the tests share: running build/aif with its output captured, reading files (slurp: the
// one file reader of the tests; a missing file reads as ""), listing a folder, the message of an
// InputError, and a scratch folder per test.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

#include "aif/error.hpp"

namespace aif::testing {

namespace fs = std::filesystem;

struct CliResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The message of the InputError that `f` throws ("" if it throws none).
template <class F>
std::string error_of(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The names of the entries of `dir`, sorted.
// Replaces `p` with `text`, bytes as they are (a test's hand-made or doctored file).
inline void write_text(const fs::path& p, const std::string& text) {
  std::ofstream f(p, std::ios::binary);
  f << text;
}

inline std::vector<std::string> file_names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Progress as a command writes it to a file (a Slurm log, CI): at least `min_lines` whole lines,
// each "<name>: ...", no carriage return and no progress bar.
inline ::testing::AssertionResult plain_progress(const std::string& err, const std::string& name, int min_lines) {
  if (err.find('\r') != std::string::npos) return ::testing::AssertionFailure() << "a carriage return in:\n" << err;
  if (!err.empty() && err.back() != '\n') return ::testing::AssertionFailure() << "an unfinished line in:\n" << err;
  std::istringstream lines(err);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    if (line.rfind(name + ": ", 0) != 0) return ::testing::AssertionFailure() << "not a progress line: " << line;
    if (line.find("[#") != std::string::npos || line.find("--]") != std::string::npos)
      return ::testing::AssertionFailure() << "a progress bar: " << line;
    ++n;
  }
  if (n < min_lines) return ::testing::AssertionFailure() << n << " lines, expected at least " << min_lines << ":\n" << err;
  return ::testing::AssertionSuccess();
}

// A fresh folder <tmp>/<prefix><test name>.<pid> for each test, removed afterwards. The
// process id keeps two test runs on one machine (two checkouts, two builds) apart.
inline fs::path scratch_dir(const std::string& prefix) {
  return fs::temp_directory_path() /
         (prefix + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "." +
          std::to_string(::getpid()));
}

class ScratchFixture : public ::testing::Test {
 protected:
  explicit ScratchFixture(std::string prefix) : prefix_(std::move(prefix)) {}
  void SetUp() override {
    dir_ = scratch_dir(prefix_);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;

 private:
  std::string prefix_;
};

// The scratch folder, and the CLI run in it.
class CliFixture : public ScratchFixture {
 protected:
  explicit CliFixture(std::string prefix) : ScratchFixture(std::move(prefix)) {}

  // Runs `aif <args>`; stdout and stderr captured. `env` (e.g. "PATH=/x") goes before the
  // command, for the shell.
  CliResult run(const std::string& args, const std::string& env = "") {
    const fs::path out = dir_ / "stdout", err = dir_ / "stderr";
    const std::string cmd = (env.empty() ? "" : env + " ") + std::string(AIF_CLI_PATH) + " " + args +
                            " >" + out.string() + " 2>" + err.string();
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    return r;
  }
};

}  // namespace aif::testing
