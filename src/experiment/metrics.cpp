#include "neurohex/experiment/metrics.hpp"

#include <algorithm>
#include <cmath>

#include "neurohex/cpg/heading_keeper.hpp"

namespace neurohex::experiment {

MetricsMeter::MetricsMeter(const sim::World& world) {
  const sim::BodyPose pose = world.body_pose();
  metrics_.rear_com_start_m = pose.com_m;
  metrics_.rear_com_final_m = pose.com_m;
  yaw_start_rad_ = pose.yaw_rad;
  const double* g = world.model()->opt.gravity;
  gravity_ = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
}

MetricsMeter::MetricsMeter(const sim::World& world, const WalkMetrics& so_far, double yaw_start_rad)
    : MetricsMeter(world) {
  metrics_ = so_far;
  yaw_start_rad_ = yaw_start_rad;
}

void MetricsMeter::observe(const sim::World& world) {
  const sim::BodyPose pose = world.body_pose();
  WalkMetrics& m = metrics_;
  m.rear_com_final_m = pose.com_m;
  m.distance_m = pose.com_m[0] - m.rear_com_start_m[0];
  m.lateral_drift_m = pose.com_m[1] - m.rear_com_start_m[1];
  m.heading_change_deg = sim::rad_to_deg(cpg::wrap_angle(pose.yaw_rad - yaw_start_rad_));
  m.max_roll_deg = std::max(m.max_roll_deg, std::abs(sim::rad_to_deg(pose.roll_rad)));
  m.max_pitch_deg = std::max(m.max_pitch_deg, std::abs(sim::rad_to_deg(pose.pitch_rad)));
  m.energy_j = world.energy_j();
  if (m.distance_m > 0.0) {
    m.cost_of_transport = m.energy_j / (world.mass_kg() * gravity_ * m.distance_m);
  } else {
    m.cost_of_transport.reset();
  }
}

}  // namespace neurohex::experiment
