#pragma once
/// @file series_log.hpp
/// The time series of a run: one row per control step, one named column per signal
/// (signals.hpp; the list is docs/signals.md). It keeps both the CSV text (written atomically at
/// the end of the run) and the typed Series (RunResult::series), from one walk of the signal
/// visitors per step, so the two cannot disagree.
#include <string>
#include <vector>

#include "neurohex/experiment/agent.hpp"
#include "neurohex/experiment/signals.hpp"

namespace neurohex::experiment {

class SeriesLog {
 public:
  /// Columns: the runner's signals, then the agent's (if any).
  explicit SeriesLog(long reserve_steps = 0, const Agent* agent = nullptr);
  /// One row: the command sent at this step and the frame/pose that followed it; the agent's
  /// signals of the same step.
  void add(const StepRecord& record, const Agent* agent = nullptr);
  const std::string& text() const { return text_; }
  const Series& series() const { return series_; }
  long rows() const { return rows_; }

 private:
  std::string text_;
  Series series_;
  std::vector<double> row_;
  long rows_ = 0;
};

/// The CSV header of a run with `agent` (no newline): the names of every column, in order.
std::vector<std::string> series_columns(const Agent* agent);

}  // namespace neurohex::experiment
