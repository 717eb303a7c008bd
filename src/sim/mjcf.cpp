#include "neurohex/sim/mjcf.hpp"

#include <fmt/format.h>

#include <cmath>

#include "neurohex/robot.hpp"

namespace neurohex::sim {

namespace {

constexpr int kMaxContacts = 200;     // MuJoCo 2.2 preallocation (a full buffer is reported)
constexpr int kMaxConstraints = 800;  // 4 pyramid rows per contact; load time grows with it
constexpr const char* kRobotCollision = "contype=\"2\" conaffinity=\"1\"";

std::string joint_xml(const RobotParams& p, int index, std::string_view axis) {
  const auto& r = p.joint_limits.of_joint(index);
  return fmt::format(
      "<joint name=\"{}\" type=\"hinge\" axis=\"{}\" limited=\"true\" range=\"{:.10f} {:.10f}\"/>",
      mj_joint_name(index), axis, deg_to_rad(r[0]), deg_to_rad(r[1]));
}

std::string capsule(double length, double radius, double mass, std::string_view rgba) {
  return fmt::format(
      "<geom type=\"capsule\" fromto=\"0 0 0 {:.6f} 0 0\" size=\"{:.6f}\" mass=\"{:.6f}\" "
      "rgba=\"{}\" {}/>",
      length, radius, mass, rgba, kRobotCollision);
}

// One leg. Its root frame is rotated so that local x points outward (sideways); local z is up.
// Mirroring: TC turns about +z (right) / −z (left) so + = forward on both sides; CTr and FTi
// turn about local −y so + = raised on both sides (robot.hpp conventions).
std::string leg_xml(const RobotParams& p, const SensorParams& s, Leg leg, double mount_x) {
  const bool left = is_left(leg);
  const std::string name(leg_name(leg));
  const double half_turn = (left ? 1.0 : -1.0) * kPi / 4;  // half of ±90°
  const double side = left ? 1.0 : -1.0;
  const double foot_centre = p.tibia_length_m - p.foot_radius_m;
  const double tibia_end = std::max(0.0, foot_centre - p.foot_radius_m);
  const int base = joint_index(leg, LegJoint::TC);
  std::string x;
  x += fmt::format("<body name=\"{}_shoulder\" pos=\"{:.6f} {:.6f} 0\" quat=\"{:.9f} 0 0 {:.9f}\">",
                   name, mount_x, side * p.mount_y_m, std::cos(half_turn), std::sin(half_turn));
  x += capsule(p.shoulder_length_m, p.segment_radius_m, p.segment_mass_kg, "0.3 0.3 0.35 1");
  x += fmt::format("<body name=\"{}_coxa\" pos=\"{:.6f} 0 0\">", name, p.shoulder_length_m);
  x += joint_xml(p, base, left ? "0 0 -1" : "0 0 1");
  x += capsule(p.coxa_length_m, p.segment_radius_m, p.segment_mass_kg, "0.8 0.5 0.1 1");
  x += fmt::format("<body name=\"{}_femur\" pos=\"{:.6f} 0 0\">", name, p.coxa_length_m);
  x += joint_xml(p, base + 1, "0 -1 0");
  x += capsule(p.femur_length_m, p.segment_radius_m, p.segment_mass_kg, "0.9 0.6 0.1 1");
  x += fmt::format("<body name=\"{}_tibia\" pos=\"{:.6f} 0 0\">", name, p.femur_length_m);
  x += joint_xml(p, base + 2, "0 -1 0");
  x += capsule(tibia_end, p.segment_radius_m, p.segment_mass_kg, "0.2 0.2 0.25 1");
  x += fmt::format(
      "<geom name=\"{}_foot\" type=\"sphere\" pos=\"{:.6f} 0 0\" size=\"{:.6f}\" mass=\"{:.6f}\" "
      "friction=\"{} 0.005 0.0001\" rgba=\"0.1 0.1 0.1 1\" {}/>",
      name, foot_centre, p.foot_radius_m, p.foot_mass_kg, p.foot_friction, kRobotCollision);
  x += fmt::format(
      "<site name=\"{}_touch\" type=\"sphere\" pos=\"{:.6f} 0 0\" size=\"{:.6f}\" "
      "rgba=\"0 1 0 0.2\"/>",
      name, foot_centre, p.foot_radius_m * s.touch_site_scale);
  x += "</body></body></body></body>\n";
  return x;
}

std::string range_site(const RobotParams& p, const SensorParams& s, std::string_view name,
                       double side) {
  const double yaw = deg_to_rad(s.range_yaw_deg), pitch = deg_to_rad(s.range_pitch_deg);
  return fmt::format(
      "<site name=\"{}\" type=\"sphere\" size=\"0.005\" pos=\"{:.6f} {:.6f} 0\" "
      "zaxis=\"{:.9f} {:.9f} {:.9f}\" rgba=\"1 0 0 1\"/>",
      name, p.front_length_m, side * s.range_y_m, std::cos(pitch) * std::cos(yaw),
      side * std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
}

std::string trunk_box(double x_centre, double length, const RobotParams& p, double mass,
                      std::string_view rgba) {
  return fmt::format(
      "<geom type=\"box\" pos=\"{:.6f} 0 0\" size=\"{:.6f} {:.6f} {:.6f}\" mass=\"{:.6f}\" "
      "rgba=\"{}\" {}/>",
      x_centre, length / 2, p.trunk_width_m / 2, p.trunk_height_m / 2, mass, rgba, kRobotCollision);
}

}  // namespace

std::string mj_joint_name(int index) {
  if (index == kBackboneJoint) return "BJ";
  const auto leg = static_cast<Leg>(index / kJointsPerLeg);
  const auto joint = static_cast<LegJoint>(index % kJointsPerLeg);
  return fmt::format("{}_{}", leg_name(leg), leg_joint_name(joint));
}

std::string robot_body_mjcf(const RobotParams& p, const SensorParams& s) {
  const double half = p.trunk_length_m / 2;
  const double bj_x = half - p.front_length_m;  // BJ position from the trunk centre
  const double rear_length = p.trunk_length_m - p.front_length_m;
  std::string x = "<body name=\"rear\" pos=\"0 0 0\"><freejoint name=\"root\"/>";
  x += trunk_box(-half + rear_length / 2, rear_length, p, p.rear_mass_kg, "0.15 0.35 0.6 1");
  for (const Leg leg : kAllLegs) {
    if (is_front(leg)) continue;
    x += leg_xml(p, s, leg, is_middle(leg) ? p.mount_x_middle_m : p.mount_x_hind_m);
  }
  x += fmt::format("<body name=\"front\" pos=\"{:.6f} 0 0\">", bj_x);
  x += joint_xml(p, kBackboneJoint, "0 -1 0");  // + = front segment tilted up
  x += trunk_box(p.front_length_m / 2, p.front_length_m, p, p.front_mass_kg, "0.2 0.45 0.75 1");
  x += range_site(p, s, "range_left", 1.0) + range_site(p, s, "range_right", -1.0);
  for (const Leg leg : kAllLegs) {
    if (is_front(leg)) x += leg_xml(p, s, leg, p.mount_x_front_m - bj_x);
  }
  x += "</body></body>\n";
  return x;
}

std::string robot_actuators_mjcf(const RobotParams& p, const SensorParams& /*s*/) {
  std::string x = "<actuator>\n";
  for (int i = 0; i < kJointCount; ++i) {
    const bool bj = i == kBackboneJoint;
    const double kp = bj ? p.bj_kp_nm_per_rad : p.leg_kp_nm_per_rad;
    const double tau = bj ? p.bj_torque_limit_nm : p.leg_torque_limit_nm;
    const auto& r = p.joint_limits.of_joint(i);
    x += fmt::format(
        "  <position name=\"{0}\" joint=\"{0}\" kp=\"{1:.6f}\" forcelimited=\"true\" "
        "forcerange=\"{2:.6f} {3:.6f}\" ctrllimited=\"true\" ctrlrange=\"{4:.10f} {5:.10f}\"/>\n",
        mj_joint_name(i), kp, -tau, tau, deg_to_rad(r[0]), deg_to_rad(r[1]));
  }
  x += "</actuator>\n<sensor>\n";
  for (const Leg leg : kAllLegs) {
    x += fmt::format("  <touch name=\"{0}_touch\" site=\"{0}_touch\"/>\n", leg_name(leg));
  }
  x += "  <rangefinder name=\"range_left\" site=\"range_left\"/>\n";
  x += "  <rangefinder name=\"range_right\" site=\"range_right\"/>\n</sensor>\n";
  return x;
}

std::string scene_mjcf(const RobotParams& p, const SensorParams& s, const TerrainParams& t) {
  const TerrainMjcf terrain = terrain_mjcf(t);
  std::string x = "<mujoco model=\"amos2\">\n<compiler angle=\"radian\"/>\n";
  x += fmt::format("<option timestep=\"{:.17g}\"/>\n", p.timestep_s());
  x += fmt::format("<size nconmax=\"{}\" njmax=\"{}\"/>\n", kMaxContacts, kMaxConstraints);
  x += fmt::format("<default><joint damping=\"{:.6f}\" armature=\"{:.6f}\"/></default>\n",
                   p.joint_damping, p.joint_armature);
  x += "<visual><global offwidth=\"1920\" offheight=\"1080\"/><quality shadowsize=\"2048\"/>"
       "<map znear=\"0.01\"/></visual>\n";
  x += "<asset>\n"
       "  <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.55 0.6 0.65\" "
       "rgb2=\"0.45 0.5 0.55\" width=\"128\" height=\"128\" mark=\"edge\" "
       "markrgb=\"0.3 0.3 0.3\"/>\n"
       "  <material name=\"floor\" texture=\"grid\" texrepeat=\"10 10\" texuniform=\"true\"/>\n"
       "  <material name=\"terrain\" rgba=\"0.7 0.55 0.4 1\"/>\n"
       "  <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.6 0.75 0.9\" "
       "rgb2=\"0.2 0.25 0.35\" width=\"64\" height=\"64\"/>\n";
  x += terrain.assets + "</asset>\n<worldbody>\n";
  x += "  <light directional=\"true\" castshadow=\"false\" pos=\"0 0 4\" dir=\"0.3 0.2 -1\"/>\n";
  x += robot_body_mjcf(p, s) + terrain.geoms + "</worldbody>\n";
  x += robot_actuators_mjcf(p, s) + "</mujoco>\n";
  return x;
}

}  // namespace neurohex::sim
