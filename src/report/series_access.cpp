#include "neurohex/report/series_access.hpp"

namespace neurohex::report {

// The columns come from the run's typed series (experiment::Series): numbers as recorded, named
// by the signal visitor (docs/signals.md), never parsed back from the CSV text.
std::vector<std::vector<double>> series_columns(const experiment::RunResult& run,
                                                const std::vector<std::string>& names) {
  std::vector<std::vector<double>> out;
  out.reserve(names.size());
  for (const auto& n : names) out.push_back(run.series.column(n));
  return out;
}

}  // namespace neurohex::report
