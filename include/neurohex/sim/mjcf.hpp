#pragma once
/// @file mjcf.hpp
/// The MJCF text of the robot and of a whole scene, generated from parameters.
///
/// Names in the model (used by World and by tests):
///  - bodies "rear" (the root, with the free joint; body id 1) and "front" (child, BJ);
///    legs "<leg>_shoulder", "<leg>_coxa", "<leg>_femur", "<leg>_tibia" (leg = R1 … L3);
///  - joints and their position actuators "<leg>_TC", "<leg>_CTr", "<leg>_FTi", "BJ", in the
///    order of robot.hpp (actuator i drives joint index i);
///  - foot geoms "<leg>_foot", touch sites/sensors "<leg>_touch" (sensor i = leg i),
///    rangefinder sites/sensors "range_left", "range_right" (sensors 6 and 7).
/// Robot geoms have contype 2 / conaffinity 1 and terrain geoms 1 / 2, so the robot collides
/// with the terrain but never with itself.
#include <string>

#include "neurohex/sim/robot_params.hpp"
#include "neurohex/sim/sensors.hpp"
#include "neurohex/sim/terrain.hpp"

namespace neurohex::sim {

/// MuJoCo name of joint/actuator index i of robot.hpp ("R1_TC", …, "BJ").
std::string mj_joint_name(int index);

/// The robot's <body> tree (root "rear" at the origin, zero joint angles).
std::string robot_body_mjcf(const RobotParams& robot, const SensorParams& sensors);
/// The robot's <actuator> and <sensor> sections.
std::string robot_actuators_mjcf(const RobotParams& robot, const SensorParams& sensors);

/// A complete MJCF document: options, visuals, assets, terrain, robot, actuators, sensors.
std::string scene_mjcf(const RobotParams& robot, const SensorParams& sensors,
                       const TerrainParams& terrain);

}  // namespace neurohex::sim
