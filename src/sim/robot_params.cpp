#include "neurohex/sim/robot_params.hpp"

#include <string>

#include "neurohex/core/validate.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::sim {

namespace {
constexpr double kMaxLengthM = 1.0;  // sanity bound on any dimension
constexpr double kMaxMassKg = 10.0;  // sanity bound on any part's mass
// Lower bounds that keep the generated model inside what MuJoCo's compiler accepts (below them
// it refuses a body as "mass is too small", a geom of zero size, or an actuator or joint range
// of zero width, with text about the generated MJCF instead of the key): 1 mm, 1 g, 1 mN·m and
// a 0.1° joint range are far outside any robot these params describe (AMOS-II: 4.2 kg, cm
// segments, 1.6 N·m servos, ranges of tens of degrees).
constexpr double kMinLengthM = 1e-3;
constexpr double kMinMassKg = 1e-3;
constexpr double kMinTorqueNm = 1e-3;
constexpr double kMinRangeWidthDeg = 0.1;
constexpr int kMaxSubsteps = 1000;
constexpr int kSegmentsPerLeg = 4;  // shoulder, coxa, femur, tibia

void require_range(std::string_view where, const std::string& key, const RangeDeg& r, double lo,
                   double hi) {
  require_in(where, key + ".lo_deg", r.lo, lo, hi);
  require_in(where, key + ".hi_deg", r.hi, r.lo + kMinRangeWidthDeg, hi);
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
  require_range(where, "bj_range", bj_range, -90.0, 90.0);
  require_in(where, "bj_normal_deg", bj_normal_deg, bj_range.lo, bj_range.hi);
  require_range(where, "tc_range", tc_range, -90.0, 90.0);
  require_range(where, "tc_range_middle", tc_range_middle, -90.0, 90.0);
  require_range(where, "ctr_range", ctr_range, -90.0, 90.0);
  require_range(where, "fti_range", fti_range, -180.0, 180.0);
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
