#include "neurohex/sim/robot_params.hpp"

#include <array>
#include <string>

#include "neurohex/core/validate.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::sim {

namespace {
constexpr double kMaxLengthM = 1.0;  // sanity bound on any dimension
constexpr double kMaxMassKg = 10.0;  // sanity bound on any part's mass
// Lower bounds that keep the generated model inside what MuJoCo's compiler accepts (below them
// it refuses a body as "mass is too small", a geom of zero size, or an actuator or joint range
// of zero width, with text about the generated MJCF instead of the key): 1 mm, 1 g and 1 mN·m
// are far outside any robot these params describe (AMOS-II: 4.2 kg, cm segments, 1.6 N·m
// servos). The joint ranges' bounds are JointLimits' (robot.hpp).
constexpr double kMinLengthM = 1e-3;
constexpr double kMinMassKg = 1e-3;
constexpr double kMinTorqueNm = 1e-3;
constexpr int kMaxSubsteps = 1000;
constexpr int kSegmentsPerLeg = 4;  // shoulder, coxa, femur, tibia

constexpr std::array<RetiredKey, 5> kRetiredKeys = {{
    {"tc_range", "joint_limits.tc_deg: [min, max] (degrees)"},
    {"tc_range_middle", "joint_limits.tc_middle_deg: [min, max] (degrees)"},
    {"ctr_range", "joint_limits.ctr_deg: [min, max] (degrees)"},
    {"fti_range", "joint_limits.fti_deg: [min, max] (degrees)"},
    {"bj_range", "joint_limits.bj_deg: [min, max] (degrees)"},
}};
}  // namespace

std::span<const RetiredKey> RobotParams::retired_keys() {
  return kRetiredKeys;
}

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
    require_in(where, key, value, kMinLengthM, kMaxLengthM);
  }
  // the rear part is trunk_length_m - front_length_m long: both must be real boxes
  require_in(where, "front_length_m", front_length_m, kMinLengthM, trunk_length_m - kMinLengthM);
  const double half = trunk_length_m / 2.0;
  for (const auto& [key, value] : {std::pair{"mount_x_front_m", mount_x_front_m},
                                   {"mount_x_middle_m", mount_x_middle_m},
                                   {"mount_x_hind_m", mount_x_hind_m}}) {
    require_in(where, key, value, -half, half);
  }
  require_in(where, "foot_radius_m", foot_radius_m, kMinLengthM, tibia_length_m / 2.0);
  for (const auto& [key, value] : {std::pair{"front_mass_kg", front_mass_kg},
                                   {"rear_mass_kg", rear_mass_kg},
                                   {"segment_mass_kg", segment_mass_kg},
                                   {"foot_mass_kg", foot_mass_kg}}) {
    require_in(where, key, value, kMinMassKg, kMaxMassKg);
  }
  joint_limits.validate(std::string(where) + ".joint_limits");
  require_in(where, "bj_normal_deg", bj_normal_deg, joint_limits.bj_deg[0], joint_limits.bj_deg[1]);
  require_in(where, "leg_torque_limit_nm", leg_torque_limit_nm, kMinTorqueNm,
             kSpecLegTorqueLimitNm);
  require_in(where, "bj_torque_limit_nm", bj_torque_limit_nm, kMinTorqueNm, kSpecBjTorqueLimitNm);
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
