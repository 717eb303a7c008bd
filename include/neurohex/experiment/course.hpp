#pragma once
/// @file course.hpp
/// The course scenario on the experiment side: each section's extent and the time the rear
/// segment's CoM passed it, for the run summary (`terrain.sections`).
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "neurohex/experiment/run_config.hpp"
#include "neurohex/sim/course.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

/// Follows a run over a course (does nothing for the other scenarios).
class CourseSummary {
 public:
  explicit CourseSummary(const RunConfig& config);
  void observe(const sim::BodyPose& pose, double time_s);
  /// summary["terrain"]["sections"] = [{kind, start_x_m, end_x_m, start_z_m, end_z_m,
  /// passed_at_s (null = not passed)}].
  void add_summary(nlohmann::json& summary) const;

 private:
  std::unique_ptr<sim::CoursePassTracker> tracker_;
};

}  // namespace neurohex::experiment

namespace neurohex::experiment {

/// `neurohex course`: the variants compared on one course.
struct CourseComparisonConfig {
  RunConfig base;                ///< scenario course, world.terrain.course, weights
  std::vector<long long> seeds;  ///< one run per seed and variant
  /// "auto", "oracle" and fixed gait names (each with its paper backbone mode).
  std::vector<std::string> variants = {"auto", "oracle", "wave", "tetrapod", "caterpillar"};
  int threads = 2;

  void validate(std::string_view where) const;
};

/// One run of one variant.
struct CourseRun {
  std::string variant;
  long long seed = 0;
  bool success = false;
  bool flipped = false;
  std::string status;
  double time_s = 0.0;  ///< success time, or the simulated time when it failed
  double distance_m = 0.0;
  double rear_x_m = 0.0;
  int gait_changes = 0;
  int sections_passed = 0;
  double cpu_realtime_factor = 0.0;
};

/// Per variant: successes, runs, median time of the successes, median distance, falls, changes.
struct CourseVariantResult {
  std::string variant;
  int runs = 0;
  int successes = 0;
  std::optional<double> median_time_s;
  double median_distance_m = 0.0;
  int falls = 0;
  double mean_gait_changes = 0.0;
  std::vector<CourseRun> per_seed;
};

/// One run of `variant` on the base config with `seed` (oracle: switched by the terrain).
CourseRun run_course_variant(const RunConfig& base, const std::string& variant, long long seed);
/// Every variant on every seed (in parallel over `threads`).
std::vector<CourseVariantResult> compare_course(const CourseComparisonConfig& config);
/// JSON keyed by variant: {successes, runs, median_time_s, median_distance_m, falls,
/// mean_gait_changes, runs_detail: [...]}.
nlohmann::json course_comparison_json(const std::vector<CourseVariantResult>& results);

}  // namespace neurohex::experiment
