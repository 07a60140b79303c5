#include "progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "aif/printable.hpp"

namespace aif::cli {

double progress_interval_seconds(std::string* problem) {
  const char* env = std::getenv("AIF_PROGRESS_SECONDS");
  if (env == nullptr || *env == '\0') return 5.0;
  char* end = nullptr;
  const double s = std::strtod(env, &end);
  if (end == env || *end != '\0' || !(s >= 0.0 && s <= 3600.0)) {
    if (problem)
      *problem = std::string("AIF_PROGRESS_SECONDS=") + env + ": expected a number of seconds in [0, 3600]; using 5";
    return 5.0;
  }
  return s;
}

std::string clock_text(double s) {
  if (!(s >= 0.0) || s > 359999.0) return "--:--";
  const int t = static_cast<int>(s + 0.5);
  char buf[32];
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
  return buf;
}

ProgressLine::ProgressLine(std::string name, bool quiet)
    : name_(std::move(name)), enabled_(!quiet), terminal_(::isatty(STDERR_FILENO) != 0) {
  if (terminal_ || !enabled_) {
    interval_s_ = 0.1;
    return;
  }
  std::string problem;
  interval_s_ = progress_interval_seconds(&problem);
  if (!problem.empty()) std::fprintf(stderr, "aif: warning: %s\n", printable(problem).c_str());
}

bool ProgressLine::due() const {
  if (!enabled_) return false;
  if (!started_) return true;
  return std::chrono::duration<double>(Clock::now() - last_).count() >= interval_s_;
}

void ProgressLine::update(const std::string& text, bool final) {
  if (!enabled_ || !(final || due())) return;
  started_ = true;
  last_ = Clock::now();
  if (terminal_) {
    std::fprintf(stderr, "\r  %s   ", text.c_str());
    if (final) std::fputc('\n', stderr);
  } else {
    std::fprintf(stderr, "%s: %s\n", name_.c_str(), text.c_str());
  }
  std::fflush(stderr);
}

}  // namespace aif::cli
