#pragma once
/// @file results.hpp
/// The table of a sweep: one row per finished point, columns `id, index, seed`, the swept
/// parameters in spec order, then every scalar of the run's summary.json flattened with dots
/// (`rear_com_final.x_m`, `fm_nrmse.R1`), sorted by name. Rows are ordered by grid index.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace neurohex::sweep {

struct ResultRow {
  std::string id;
  std::size_t index = 0;
  std::uint64_t seed = 0;
  std::vector<std::pair<std::string, std::string>> parameters;  ///< key, value
  std::vector<std::pair<std::string, std::string>> metrics;     ///< flattened summary
};

/// The row of one run folder when it is complete: point.json and summary.json both exist and
/// parse (summary.json is written last by `neurohex run`, point.json before the run starts);
/// nullopt for a folder a killed or crashed run left half written.
std::optional<ResultRow> read_complete_run(const std::filesystem::path& run_dir);

/// Reads every complete point under dir/runs/ (read_complete_run); folders whose name starts
/// with '.' (running, interrupted or crashed) and incomplete folders are left out.
std::vector<ResultRow> collect_rows(const std::filesystem::path& dir);

/// CSV text of the rows (RFC 4180 quoting where needed).
std::string rows_to_csv(const std::vector<ResultRow>& rows);

}  // namespace neurohex::sweep
