#pragma once
/// @file markdown.hpp
/// report.md from the typed results, the judged claims and the written figures.
#include <string>
#include <vector>

#include "neurohex/report/claims.hpp"
#include "neurohex/report/figures.hpp"

namespace neurohex::report {

/// How the report was made (its first paragraph).
struct ReportRun {
  ReproduceMode mode = ReproduceMode::Full;
  int threads = 2;
  double wall_time_s = 0.0;
};

std::string ablation_table(const Results& results);
std::string matrix_table(const Results& results);
std::string limits_table(const Results& results);
/// The "Settings" section: which forward-model setting each of Fig. 3a, 3b and 4 uses and why,
/// and the claims' thresholds.
std::string settings_section(const ReproduceSettings& settings, const ClaimThresholds& thresholds);

/// The whole report.md.
std::string render_report(const Results& results, const ReproduceSettings& settings,
                          const std::vector<Claim>& claims,
                          const std::vector<WrittenFigure>& figures, const ReportRun& run);

}  // namespace neurohex::report
