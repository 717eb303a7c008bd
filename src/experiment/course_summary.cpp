#include <string>

#include "neurohex/experiment/course.hpp"

namespace neurohex::experiment {

CourseSummary::CourseSummary(const RunConfig& config) {
  if (config.scenario != sim::TerrainKind::Course) return;
  tracker_ =
      std::make_unique<sim::CoursePassTracker>(sim::load_course(config.world.terrain.course));
}

void CourseSummary::observe(const sim::BodyPose& pose, double time_s) {
  if (tracker_) tracker_->observe(pose.com_m[0], time_s);
}

void CourseSummary::add_summary(nlohmann::json& summary) const {
  if (!tracker_) return;
  nlohmann::json list = nlohmann::json::array();
  const auto& ext = tracker_->extents();
  for (std::size_t i = 0; i < ext.size(); ++i) {
    const double t = tracker_->passed_at_s()[i];
    list.push_back({{"kind", std::string(sim::section_name(ext[i].kind))},
                    {"start_x_m", ext[i].start_x_m},
                    {"end_x_m", ext[i].end_x_m},
                    {"start_z_m", ext[i].start_z_m},
                    {"end_z_m", ext[i].end_z_m},
                    {"passed_at_s", t >= 0.0 ? nlohmann::json(t) : nlohmann::json(nullptr)}});
  }
  summary["terrain"]["sections"] = list;
}

}  // namespace neurohex::experiment
