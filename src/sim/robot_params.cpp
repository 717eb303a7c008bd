#include "neurohex/sim/robot_params.hpp"

#include <string>

#include "neurohex/core/validate.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::sim {

namespace {
constexpr double kMaxLengthM = 1.0;  // sanity bound on any dimension
constexpr double kMaxMassKg = 10.0;  // sanity bound on any part's mass
constexpr int kMaxSubsteps = 1000;
constexpr int kSegmentsPerLeg = 4;  // shoulder, coxa, femur, tibia

void require_range(std::string_view where, const std::string& key, const RangeDeg& r, double lo,
                   double hi) {
  require_in(where, key + ".lo_deg", r.lo, lo, hi);
  require_in(where, key + ".hi_deg", r.hi, r.lo, hi, Bounds::OpenLow);
}
}  // namespace

double RobotParams::timestep_s() const {
  return kControlStepS / substeps;
}

double RobotParams::total_mass_kg() const {
  const double leg = kSegmentsPerLeg * segment_mass_kg + foot_mass_kg;
  return front_mass_kg + rear_mass_kg + kLegCount * leg;
}

void RobotParams::validate(std::string_view where) const {
  for (const auto& [key, value] : {std::pair{"trunk_length_m", trunk_length_m},
                                   {"trunk_width_m", trunk_width_m},
                                   {"trunk_height_m", trunk_height_m},
                                   {"shoulder_length_m", shoulder_length_m},
                                   {"coxa_length_m", coxa_length_m},
                                   {"femur_length_m", femur_length_m},
                                   {"tibia_length_m", tibia_length_m},
                                   {"segment_radius_m", segment_radius_m},
                                   {"foot_radius_m", foot_radius_m},
                                   {"mount_y_m", mount_y_m}}) {
    require_in(where, key, value, 0.0, kMaxLengthM, Bounds::OpenLow);
  }
  require_in(where, "front_length_m", front_length_m, 0.0, trunk_length_m, Bounds::Open);
  const double half = trunk_length_m / 2.0;
  for (const auto& [key, value] : {std::pair{"mount_x_front_m", mount_x_front_m},
                                   {"mount_x_middle_m", mount_x_middle_m},
                                   {"mount_x_hind_m", mount_x_hind_m}}) {
    require_in(where, key, value, -half, half);
  }
  require_in(where, "foot_radius_m", foot_radius_m, 0.0, tibia_length_m / 2.0, Bounds::OpenLow);
  for (const auto& [key, value] : {std::pair{"front_mass_kg", front_mass_kg},
                                   {"rear_mass_kg", rear_mass_kg},
                                   {"segment_mass_kg", segment_mass_kg},
                                   {"foot_mass_kg", foot_mass_kg}}) {
    require_in(where, key, value, 0.0, kMaxMassKg, Bounds::OpenLow);
  }
  require_range(where, "bj_range", bj_range, -90.0, 90.0);
  require_in(where, "bj_normal_deg", bj_normal_deg, bj_range.lo, bj_range.hi);
  require_range(where, "tc_range", tc_range, -90.0, 90.0);
  require_range(where, "tc_range_middle", tc_range_middle, -90.0, 90.0);
  require_range(where, "ctr_range", ctr_range, -90.0, 90.0);
  require_range(where, "fti_range", fti_range, -180.0, 180.0);
  require_in(where, "leg_torque_limit_nm", leg_torque_limit_nm, 0.0, kSpecLegTorqueLimitNm,
             Bounds::OpenLow);
  require_in(where, "bj_torque_limit_nm", bj_torque_limit_nm, 0.0, kSpecBjTorqueLimitNm,
             Bounds::OpenLow);
  require_in(where, "max_joint_speed_rad_s", max_joint_speed_rad_s, 0.0, kSpecMaxJointSpeedRadS,
             Bounds::OpenLow);
  require_in(where, "foot_friction", foot_friction, 0.0, kSpecMaxFriction, Bounds::OpenLow);
  require_positive(where, "leg_kp_nm_per_rad", leg_kp_nm_per_rad);
  require_positive(where, "bj_kp_nm_per_rad", bj_kp_nm_per_rad);
  require_in(where, "joint_damping", joint_damping, 0.0, 1e3);
  require_in(where, "joint_armature", joint_armature, 0.0, 1.0);
  require_in(where, "substeps", substeps, 1, kMaxSubsteps);
}

}  // namespace neurohex::sim
