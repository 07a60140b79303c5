// Progress of a long command (aif eval, aif soak, aif render) on stderr. On a terminal: one
// line redrawn in place (carriage returns), at most ten times a second. Anywhere else (a Slurm
// log, CI, a pipe): a plain line, no carriage return, at the start, then every few seconds
// (AIF_PROGRESS_SECONDS, default 5) and at the end, so a log shows the run moving without
// filling up.
#pragma once

#include <chrono>
#include <string>

namespace aif::cli {

class ProgressLine {
 public:
  // `name` starts every plain line ("aif eval"); `quiet`: nothing at all.
  ProgressLine(std::string name, bool quiet);

  // Shows `text` when the line is due (always when `final`, the last call). On a terminal the
  // final call ends the line.
  void update(const std::string& text, bool final = false);
  // Whether update() would print now: lets a caller skip building text.
  bool due() const;

  bool terminal() const { return terminal_; }

 private:
  using Clock = std::chrono::steady_clock;
  std::string name_;
  bool enabled_ = false, terminal_ = false, started_ = false;
  double interval_s_ = 5.0;
  Clock::time_point last_{};
};

// The interval between plain lines: AIF_PROGRESS_SECONDS when it is a number in [0, 3600]
// (0: a line at every update), else 5 s; a value that is not such a number is said in `problem`
// (the command warns "aif: warning: AIF_PROGRESS_SECONDS=x: ..." and goes on).
double progress_interval_seconds(std::string* problem = nullptr);

// "0:42", "1:02:03"; "--:--" for a negative or huge time (an ETA not known yet).
std::string clock_text(double seconds);

}  // namespace aif::cli
