#include "neurohex/sweep/folder.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <nlohmann/json.hpp>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/escape.hpp"
#include "neurohex/core/series_io.hpp"

namespace neurohex::sweep {

namespace fs = std::filesystem;

namespace {
constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;

void make_runs_folder(const fs::path& out) {
  const fs::path runs = out / "runs";
  std::error_code ec;
  fs::create_directories(runs, ec);
  if (ec || !fs::is_directory(runs)) {
    throw InputError(fmt::format("--out {}: cannot create the folder {}: {}", out.string(),
                                 runs.string(),
                                 ec ? ec.message() : "a file of that name is in the way"));
  }
}
}  // namespace

std::string grid_fingerprint(const std::vector<RunPoint>& grid) {
  std::uint64_t h = kFnvOffset;
  for (const auto& p : grid) {
    for (const unsigned char c : p.id + ";") {
      h ^= c;
      h *= kFnvPrime;
    }
  }
  return fmt::format("g{:016x}-{}", h, grid.size());
}

std::string recorded_fingerprint(const fs::path& dir) {
  const fs::path record = dir / kSweepRecord;
  std::error_code ec;
  if (!fs::exists(record, ec)) return "";
  try {
    return nlohmann::json::parse(read_text_file(record)).at("grid").get<std::string>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(
        fmt::format("{}: not a sweep record: {}", record.string(), escaped(untagged(e.what()))));
  }
}

void claim_sweep_folder(const fs::path& out, const std::vector<RunPoint>& grid,
                        const std::string& spec_file) {
  make_runs_folder(out);
  const std::string mine = grid_fingerprint(grid);
  const std::string there = recorded_fingerprint(out);
  if (there.empty()) {
    const nlohmann::json record = {{"grid", mine}, {"points", grid.size()}, {"spec", spec_file}};
    write_file_atomically(out / kSweepRecord, record.dump(2) + "\n");
  } else if (there != mine) {
    throw InputError(fmt::format(
        "--out {}: the folder holds the results of another sweep grid ({} records {}, this spec "
        "{} gives {}); use a new folder for this spec (sweep merge joins folders)",
        out.string(), kSweepRecord, there, spec_file, mine));
  }
}

}  // namespace neurohex::sweep
