#pragma once
/// @file progress.hpp
/// A progress bar on stderr for runs longer than a few seconds. It stays silent for the first
/// `delay_s` seconds, then redraws at most every `interval_s`. When stderr is not a terminal (a
/// Slurm or CI log) it prints a plain line every 10 s instead, so a log sees progress too.
#include <chrono>
#include <string>

namespace neurohex::experiment {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total, bool enabled, double delay_s = 2.0,
              double interval_s = 0.25, double log_interval_s = 10.0);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  /// Reports `done` of `total` steps.
  void update(long done);
  /// Ends the line if anything was drawn.
  void finish();

 private:
  std::string label_;
  long total_;
  bool enabled_;
  double delay_s_;
  double interval_s_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
  bool drawn_ = false;
  double log_interval_s_;
  bool terminal_ = true;
};

/// True when stderr is a terminal.
bool stderr_is_terminal();

}  // namespace neurohex::experiment
