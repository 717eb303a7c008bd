#pragma once
/// @file series_log.hpp
/// The CSV time series of a run: one row per control step, one named column per signal:
///   step, time_s, target.<joint> (rad) ×19, angle.<joint> (rad) ×19, contact.<leg> ×6,
///   stance.<leg> (1/0) ×6, range.left, range.right, x_m, y_m, z_m (rear CoM), roll_deg,
///   pitch_deg, yaw_deg.
/// Joint names as robot.hpp joint_name ("R1.TC" … "BJ").
#include <array>
#include <string>

#include "neurohex/experiment/agent.hpp"
#include "neurohex/robot.hpp"
#include "neurohex/sim/world.hpp"

namespace neurohex::experiment {

/// Builds the CSV text in memory (written atomically at the end of the run).
class SeriesLog {
 public:
  /// `extra_header`: the agent's own columns (Agent::csv_header), appended to every row.
  explicit SeriesLog(long reserve_steps = 0, const std::string& extra_header = {});
  /// One row: the command sent at this step and the frame/pose that followed it.
  void add(long step, const MotorCommand& command, const SensorFrame& frame,
           const std::array<bool, kLegCount>& stance, const sim::BodyPose& pose,
           const Agent* agent = nullptr);
  const std::string& text() const { return text_; }
  long rows() const { return rows_; }

 private:
  std::string text_;
  long rows_ = 0;
};

}  // namespace neurohex::experiment
