// neurohex sweep: run a parameter grid over local cores or one shard of a Slurm array;
// neurohex sweep merge: join the shards' results.
#include <fmt/format.h>
#include <unistd.h>

#include <climits>
#include <filesystem>
#include <memory>
#include <thread>

#include "command.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/folder_lock.hpp"
#include "neurohex/sweep/folder.hpp"
#include "neurohex/sweep/runner.hpp"
#include "neurohex/sweep/spec.hpp"

namespace neurohex::cli {
namespace {

struct SweepArgs {
  std::string spec;
  std::string out;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string shard = "0/1";
  bool list = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
};

std::filesystem::path self_executable() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) throw InputError("cannot locate the neurohex executable (/proc/self/exe)");
  return exe;
}

/// Creates the output folder, or says why it cannot be (a file in the way, no permission).
void make_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError(fmt::format("--out {}: cannot create the folder: {}", dir.string(),
                                 ec ? ec.message() : "a file of that name is in the way"));
  }
}

/// `sweep merge` joins the shards of one grid; folders of different grids are refused (folders
/// without a record, made before it existed, are joined as before).
void require_one_grid(const std::vector<std::filesystem::path>& dirs) {
  std::string first;
  std::filesystem::path first_dir;
  for (const auto& d : dirs) {
    const std::string grid = sweep::recorded_fingerprint(d);
    if (grid.empty()) continue;
    if (first.empty()) {
      first = grid;
      first_dir = d;
    } else if (grid != first) {
      throw InputError(fmt::format(
          "sweep merge: {} and {} hold different sweep grids ({} and {} in their {}); merge only "
          "the shards of one sweep",
          first_dir.string(), d.string(), first, grid, sweep::kSweepRecord));
    }
  }
}

void print_grid(const std::vector<sweep::RunPoint>& points, const sweep::SweepSpec& spec) {
  for (const auto& p : points) {
    std::string values;
    for (std::size_t i = 0; i < p.values.size(); ++i) {
      values += fmt::format(" {}={}", spec.parameters[i].key, p.values[i]);
    }
    fmt::print("{} {} seed={}{}\n", p.index, p.id, p.seed, values);
  }
}

void run(const SweepArgs& a) {
  if (a.spec.empty() || a.out.empty()) {
    throw InputError("neurohex sweep: --spec and --out are required (or use 'sweep merge')");
  }
  const auto spec = sweep::load_spec(a.spec);
  const auto [k, n] = sweep::parse_shard(a.shard);
  const auto grid = sweep::expand_grid(spec);
  const auto points = sweep::select_shard(grid, k, n);
  if (a.list) {
    print_grid(points, spec);
    return;
  }
  make_output_folder(a.out);
  const FolderLock lock(a.out, "--out " + a.out);
  sweep::claim_sweep_folder(a.out, grid, a.spec);
  sweep::RunnerOptions options{self_executable(), a.out, a.jobs, ::isatty(STDERR_FILENO) != 0};
  const auto outcome = sweep::run_sweep(spec, points, options);
  fmt::print(
      "sweep: {} points in shard {}: {} ran, {} already done, {} failed experiments, "
      "{:.1f} s; results in {}/results.csv\n",
      outcome.total, a.shard, outcome.ran, outcome.skipped, outcome.failed, outcome.wall_time_s,
      a.out);
}

void merge(const SweepArgs& a) {
  std::vector<std::filesystem::path> dirs(a.merge_dirs.begin(), a.merge_dirs.end());
  require_one_grid(dirs);
  make_output_folder(a.merge_out);
  const auto rows = sweep::write_results(dirs, a.merge_out);
  fmt::print("sweep merge: {} rows from {} folder(s) into {}/results.csv\n", rows, dirs.size(),
             a.merge_out);
}

Registration reg{[](CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  auto* sub = app.add_subcommand("sweep", "Run a parameter sweep (grid × seeds) in parallel");
  sub->add_option("--spec", args->spec, "Sweep file (YAML, see docs/sweeps.md)");
  sub->add_option("--out", args->out, "Output folder (resumable: finished runs are skipped)");
  sub->add_option("--jobs", args->jobs, "Runs at once (default: number of cores)")
      ->check(CLI::Range(1, 256));
  sub->add_option("--shard", args->shard,
                  "Run only shard K of N (K zero-based), e.g. $SLURM_ARRAY_TASK_ID/4");
  sub->add_flag("--list", args->list, "Print the grid points of this shard and exit");
  auto* m = sub->add_subcommand("merge", "Join the results of several sweep folders (shards)");
  m->add_option("dirs", args->merge_dirs, "Sweep folders")
      ->required()
      ->check(CLI::ExistingDirectory);
  m->add_option("--out", args->merge_out, "Folder for the merged results.csv")->required();
  m->callback([args] { merge(*args); });
  add_sweep_report(*sub);
  sub->callback([args, m, sub] {
    if (m->parsed() || sub->get_subcommand("report")->parsed()) return;
    run(*args);
  });
}};

}  // namespace
}  // namespace neurohex::cli
