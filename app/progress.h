#pragma once
// One updating status line on stderr for long work (solve's iterations and subtasks,
// bench's runs, frames). Only on a terminal and not with -q: a log file or a pipe gets
// no carriage returns, and stdout (tables, results) never carries it.
#include <chrono>
#include <string>

namespace anticipate::app {

class ProgressLine {
 public:
  // Shows nothing unless `wanted` and stderr is a terminal.
  explicit ProgressLine(bool wanted);
  ~ProgressLine();  // clears the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  // Replaces the line; at most ~10 times a second unless `force` (a redraw per trial
  // would cost more than the trial on a slow terminal).
  void Show(const std::string& text, bool force = false);
  // Removes the line (before stdout prints on the same terminal, and at the end).
  void Clear();

 private:
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_{};
};

// "12 s", "3 min 05 s", "1 h 02 min": a duration for a progress line.
std::string DurationText(double seconds);

}  // namespace anticipate::app
