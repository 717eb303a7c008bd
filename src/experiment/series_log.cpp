#include "neurohex/experiment/series_log.hpp"

#include <fmt/format.h>

#include <iterator>

namespace neurohex::experiment {

namespace {
constexpr std::size_t kBytesPerRow = 2000;  // reserve estimate (with the adaptive columns)

std::string header(const std::string& extra) {
  std::string h = "step,time_s";
  for (int i = 0; i < kJointCount; ++i) h += ",target." + joint_name(i);
  for (int i = 0; i < kJointCount; ++i) h += ",angle." + joint_name(i);
  for (const Leg leg : kAllLegs) h += ",contact." + std::string(leg_name(leg));
  for (const Leg leg : kAllLegs) h += ",stance." + std::string(leg_name(leg));
  h += ",range.left,range.right,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg,steer.I3,steer.I4";
  h += extra;
  h += '\n';
  return h;
}
}  // namespace

SeriesLog::SeriesLog(long reserve_steps, const std::string& extra_header) {
  text_.reserve(static_cast<std::size_t>(reserve_steps) * kBytesPerRow);
  text_ = header(extra_header);
}

void SeriesLog::add(long step, const MotorCommand& command, const SensorFrame& frame,
                    const std::array<bool, kLegCount>& stance, const sim::BodyPose& pose,
                    const Agent* agent) {
  auto out = std::back_inserter(text_);
  fmt::format_to(out, "{},{:.6f}", step, frame.time_s);
  for (double v : command.target_rad) fmt::format_to(out, ",{:.6f}", v);
  for (double v : frame.joint_angle_rad) fmt::format_to(out, ",{:.6f}", v);
  for (double v : frame.foot_contact) fmt::format_to(out, ",{:.4f}", v);
  for (bool s : stance) fmt::format_to(out, ",{}", s ? 1 : 0);
  fmt::format_to(out, ",{:.4f},{:.4f},{:.5f},{:.5f},{:.5f},{:.3f},{:.3f},{:.3f}", frame.range[0],
                 frame.range[1], pose.com_m[0], pose.com_m[1], pose.com_m[2],
                 sim::rad_to_deg(pose.roll_rad), sim::rad_to_deg(pose.pitch_rad),
                 sim::rad_to_deg(pose.yaw_rad));
  const std::array<double, 2> steering = agent ? agent->report().steering : AgentReport{}.steering;
  fmt::format_to(out, ",{:.5f},{:.5f}", steering[0], steering[1]);
  if (agent) agent->append_csv(text_);
  text_ += '\n';
  ++rows_;
}

}  // namespace neurohex::experiment
