#pragma once
/// @file course.hpp
/// The course scenario on the experiment side: each section's extent and the time the rear
/// segment's CoM passed it, for the run summary (`terrain.sections`).
#include <memory>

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
