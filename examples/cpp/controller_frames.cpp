// The AMOS-II controller (neurohex::control) stepped on hand-made sensor frames, as on a robot
// of your own: each step, give it what the sensors read and send the 19 joint targets it returns
// to your motors. Here an ideal servo (every joint reaches its target) and a foot contact made
// from each leg's CTr angle (down while it is below 0 rad) stand in for the robot.
#include <cmath>
#include <cstdio>

#include "neurohex/control/controller.hpp"

namespace {

constexpr long kSteps = 270;           // 10 s at the 27 Hz control rate
constexpr std::uint64_t kSeed = 1;     // the forward models' reservoirs are drawn from it
constexpr double kStanceCtrRad = 0.0;  // this stand-in robot's foot touches below this CTr angle

}  // namespace

int main() {
  using namespace neurohex;
  control::ControllerParams params;  // every parameter has a documented default
  control::Controller controller(params, cpg::Gait::Tetrapod, kSeed);  // models learn online

  SensorFrame frame;
  MotorCommand command;
  double sum_abs_error = 0.0;
  for (long t = 0; t < kSteps; ++t) {
    command = controller.step(frame);
    frame.time_s = static_cast<double>(t + 1) * kControlStepS;
    frame.joint_angle_rad = command.target_rad;  // the ideal servo
    for (const Leg leg : kAllLegs) {
      const auto i = static_cast<std::size_t>(leg_index(leg));
      const double ctr =
          command.target_rad[static_cast<std::size_t>(joint_index(leg, LegJoint::CTr))];
      frame.foot_contact[i] = ctr < kStanceCtrRad ? 1.0 : 0.0;
    }
    if (t >= kSteps / 2) sum_abs_error += std::abs(controller.telemetry().legs[0].fm.error);
  }
  const auto r1 = [&](LegJoint j) {
    return command.target_rad[static_cast<std::size_t>(joint_index(Leg::R1, j))];
  };
  std::printf("after %ld steps: R1 targets TC %.3f CTr %.3f FTi %.3f rad, BJ %.3f rad\n", kSteps,
              r1(LegJoint::TC), r1(LegJoint::CTr), r1(LegJoint::FTi),
              command.target_rad[static_cast<std::size_t>(kBackboneJoint)]);
  std::printf("R1 forward model: mean |error| %.3f over the second half\n",
              sum_abs_error / static_cast<double>(kSteps - kSteps / 2));
  return 0;
}
