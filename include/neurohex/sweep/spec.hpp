#pragma once
/// @file spec.hpp
/// A parameter sweep: a base scenario and config, parameters with lists or ranges, and seeds.
/// The grid is the Cartesian product of every parameter's values and the seeds, in a fixed
/// order (the first parameter varies slowest, the seed fastest).
///
/// Sweep file (YAML):
/// @code
///   scenario: gap                    # required: flat, gap, obstacle, stairs, uneven
///   gait: caterpillar                # optional (the scenario's default otherwise)
///   steps: 810                       # optional (the scenario's time limit otherwise)
///   config: base.yaml                # optional base config, relative to the sweep file
///   args: [--ablation, pure_cpg]     # optional extra arguments for every `neurohex run`
///                                    # (path values relative to the sweep file)
///   parameters:                      # dotted keys into the run config (configs/run.yaml)
///     world.terrain.gap_width_m: [0.10, 0.15, 0.20]
///     agent.integrator.search_threshold: {from: 0.3, to: 0.6, step: 0.1}
///   seeds: [1, 2, 3]                 # or {from: 1, count: 10}
/// @endcode
/// Every relative path is relative to the file that names it (spec_paths.hpp): the spec's
/// `config:`, the path values in `args:` and path keys in `parameters:` (weights,
/// world.terrain.course) to the sweep file; the base config's own path keys to the base config.
/// The spec holds them resolved, so a sweep gives the same runs from any folder; the point ids
/// hash the spec as written, so they do not depend on the folder either.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace neurohex::sweep {

/// One swept parameter: a dotted config key and its values (kept as YAML scalars' text).
struct Parameter {
  std::string key;
  std::vector<std::string> values;
};

struct SweepSpec {
  std::string scenario;
  std::string gait;                ///< empty = the scenario's default
  long long steps = 0;             ///< 0 = the scenario's time limit
  std::filesystem::path config;    ///< absolute; empty = no base config
  std::vector<std::string> args;   ///< extra `neurohex run` arguments, path values absolute
  std::filesystem::path base_dir;  ///< the sweep file's folder (absolute)
  std::string config_as_written;   ///< `config:` as the file has it (for the point ids)
  std::vector<std::string> args_as_written;  ///< `args:` as the file has it (for the point ids)
  std::vector<Parameter> parameters;
  std::vector<std::uint64_t> seeds;
};

/// One point of the grid.
struct RunPoint {
  std::size_t index = 0;  ///< position in the grid
  std::string id;  ///< stable hash of the spec, the values and the seed, e.g. "p3f2a9c1e0b7d4a12"
  std::vector<std::string> values;  ///< one per parameter, in spec order
  std::uint64_t seed = 0;
};

/// Largest grid accepted (a typo in a range should not start a million runs).
inline constexpr std::size_t kMaxGridSize = 1000000;

/// Parses a sweep file; throws InputError naming the file and key.
SweepSpec load_spec(const std::filesystem::path& path);
/// Parses a sweep from YAML text; `source` names it in messages and relative paths are
/// relative to `base_dir` (the sweep file's folder).
SweepSpec parse_spec(const std::string& text, const std::string& source,
                     const std::filesystem::path& base_dir);

/// Every point of the grid, in order.
std::vector<RunPoint> expand_grid(const SweepSpec& spec);

/// Shard K of N (0 ≤ K < N): the points whose index ≡ K (mod N).
std::vector<RunPoint> select_shard(const std::vector<RunPoint>& points, int shard, int shards);

/// Parses "K/N"; throws InputError unless 0 ≤ K < N.
std::pair<int, int> parse_shard(const std::string& text);

/// The run's config: the base config with each parameter of the point set at its dotted key,
/// its path keys resolved (the base config's against the base config's folder, the
/// parameters' against the sweep file's).
YAML::Node point_config(const SweepSpec& spec, const RunPoint& point);

}  // namespace neurohex::sweep
