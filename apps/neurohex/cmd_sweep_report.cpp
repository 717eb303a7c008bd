/// `neurohex sweep report DIR`: per-point success rate and median success time of a sweep (its
/// seeds aggregated), written to DIR/points.csv and printed; plot it with
/// `scripts/plot_sweep.py DIR/points.csv OUT.png`. Hooked into `neurohex sweep` by
/// add_sweep_report() (cmd_sweep.cpp).
#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <string>

#include "command.hpp"
#include "neurohex/core/atomic_file.hpp"
#include "neurohex/sweep/points.hpp"
#include "neurohex/sweep/results.hpp"

namespace neurohex::cli {

namespace {

void report(const std::string& dir) {
  const auto rows = sweep::collect_rows(dir);
  if (rows.empty())
    throw InputError(fmt::format("sweep report {}: no finished runs under {}/runs", dir, dir));
  const auto points = sweep::summarise_points(rows);
  const std::filesystem::path out = std::filesystem::path(dir) / "points.csv";
  write_file_atomically(out, sweep::points_to_csv(points));
  for (const auto& p : points) {
    std::string values;
    for (const auto& [key, value] : p.parameters) values += fmt::format("{}={} ", key, value);
    const auto rate = p.success_rate();
    fmt::print("{}success {}/{}{}{}\n", values, p.successes, p.judged,
               rate ? fmt::format(" ({:.0f} %)", 100.0 * *rate) : std::string(" (no criterion)"),
               p.median_success_time_s
                   ? fmt::format(", median time {:.1f} s", *p.median_success_time_s)
                   : std::string());
  }
  fmt::print("sweep report: {} points from {} runs in {}\n", points.size(), rows.size(),
             out.string());
  set_exit_code(kExitOk);
}

}  // namespace

void add_sweep_report(CLI::App& sweep_command) {
  auto dir = std::make_shared<std::string>();
  auto* r = sweep_command.add_subcommand(
      "report", "Per-point success rate over the seeds of a sweep folder (DIR/points.csv)");
  r->add_option("dir", *dir, "Sweep folder")->required()->check(CLI::ExistingDirectory);
  r->callback([dir] { report(*dir); });
}

}  // namespace neurohex::cli
