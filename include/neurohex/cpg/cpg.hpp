#pragma once
/// @file cpg.hpp
/// The CPG layer in one call: neural locomotion control of model.md §2 ([ref] Manoonpong et al.),
/// from the modulatory input MI to 19 joint targets. Depends only on robot.hpp and core/.
///
/// Pipeline of one control step (cpg_step), each stage in its own header:
///
///     MI ──► SO(2) oscillator ──► PCPG (×2) ──► PSN (I2) ──► n10, n11
///                                                  │            │
///     yaw ──► heading keeper ──► I3, I4 ──► VRN left/right ◄────┘
///                                                  │
///                       premotor neurons (R3) ◄────┘
///                                │
///                  delay lines per leg (model.md §2.6) ──► stance clamp ──► stance flag,
///                                │                                      efference copy
///                  joint mapping (walking ranges, stance posture, reflex offsets, limits)
///                                │
///                       MotorCommand (19 targets, radians, robot.hpp conventions)
///
/// Changing MI while walking is smooth: the effective MI follows the requested one at most
/// `mi_slew_per_step` per step, so the oscillator, the PCPG ramps and the delay lines move
/// continuously from one gait to the other.
///
/// Example:
/// @code
///   neurohex::cpg::Cpg cpg;                      // model defaults (docs/model.md), wave gait
///   neurohex::cpg::CpgInput in;
///   in.mi = neurohex::cpg::gait_mi(neurohex::cpg::Gait::Tripod);
///   for (int t = 0; t < 1000; ++t) {
///     in.yaw_rad = measured_yaw();               // heading keeper (on by default)
///     const auto& out = cpg.step(in);            // out.command.target_rad[...], out.stance
///   }
/// @endcode
#include <array>
#include <limits>
#include <optional>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/cpg/gait.hpp"
#include "neurohex/cpg/heading_keeper.hpp"
#include "neurohex/cpg/joint_mapping.hpp"
#include "neurohex/cpg/leg_coordination.hpp"
#include "neurohex/cpg/pcpg.hpp"
#include "neurohex/cpg/premotor.hpp"
#include "neurohex/cpg/psn.hpp"
#include "neurohex/cpg/so2_oscillator.hpp"
#include "neurohex/cpg/vrn.hpp"
#include "neurohex/robot.hpp"

namespace neurohex::cpg {

/// All parameters of the layer; every default is the model.md/[ref] value.
struct CpgParams {
  So2Params oscillator;
  PcpgParams pcpg;
  PsnParams psn;
  VrnParams vrn;
  PremotorParams premotor;
  LegCoordinationParams legs;
  JointMapParams joints;
  HeadingSchedule heading;
  /// Largest change of the effective MI per control step when the requested MI changes
  /// [choose: measured smooth in tests/cpg/test_gait_change.cpp; docs/cpg.md]. 0 = jump at once.
  double mi_slew_per_step = 0.001;

  /// Throws InputError naming `where` and the offending key.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(oscillator, pcpg, psn, vrn, premotor, legs, joints, heading, mi_slew_per_step)
};

/// What the layer reads each control step.
struct CpgInput {
  double mi = 0.04;  ///< requested MI in [kMinMi, kMaxMi] (a gait: gait_mi(Gait::…))
  double i2 = 1.0;   ///< PSN input I2 (model.md §2.4: 1 = walk forward)
  /// Base VRN inputs I3 (left), I4 (right); −1 = straight (model.md §2.5). The heading keeper adds
  /// its correction to these.
  Steering steering{};
  double yaw_rad = 0.0;  ///< measured body yaw (SensorFrame::yaw_rad), for the heading keeper
  /// Heading to keep (radians); NaN = the first yaw seen after reset.
  double heading_target_rad = std::numeric_limits<double>::quiet_NaN();
  /// Per-leg reflex offsets (order R1 R2 R3 L1 L2 L3); zero = pure CPG.
  std::array<LegOffsets, kLegCount> offsets{};
  /// Backbone command in network units [−1, 1] (↦ ±45°); empty = the normal posture (≈ −2°).
  std::optional<double> bj_command;
};

/// What the layer writes each control step.
struct CpgOutput {
  MotorCommand command;  ///< 19 joint targets, radians, robot.hpp conventions, within limits
  std::array<bool, kLegCount> stance{};            ///< true = stance, false = swing
  std::array<double, kLegCount> efference_copy{};  ///< clamped CTr signal (network units)
  std::array<LegSignals, kLegCount> legs{};        ///< network signals per leg
  std::array<double, 2> oscillator{};              ///< o1, o2
  std::array<double, 2> pcpg{};                    ///< p0, p1
  double mi = 0.0;                                 ///< effective MI of this step
  Steering steering{};                             ///< I3, I4 used this step
};

/// Everything that changes while running.
struct CpgState {
  So2State oscillator;
  std::array<PcpgState, 2> pcpg{};
  PsnState psn;
  LegCoordinationState legs;
  HeadingKeeperState heading;
  double mi = 0.04;       ///< effective MI (follows the requested MI, see mi_slew_per_step)
  MotorCommand previous;  ///< last step's targets (for LegOffsets::hold_tc)
  long long steps = 0;    ///< control steps done since reset
};

/// The state at t = 0 for a start at `initial_mi` (delay lines empty = all legs in stance).
CpgState make_cpg_state(const CpgParams& params, double initial_mi);

/// One control step. Throws InputError for an MI outside [kMinMi, kMaxMi] or a non-finite
/// input. No heap allocation.
CpgOutput cpg_step(const CpgParams& params, CpgState& state, const CpgInput& input);

/// Convenience owner of validated params and their state.
class Cpg {
 public:
  /// Validates params (throws InputError) and resets to `initial_mi`.
  explicit Cpg(const CpgParams& params = {}, double initial_mi = 0.04);
  /// One control step; the returned reference stays valid until the next call.
  const CpgOutput& step(const CpgInput& input);
  void reset(double initial_mi);
  const CpgParams& params() const { return params_; }
  const CpgState& state() const { return state_; }
  const CpgOutput& output() const { return output_; }

 private:
  CpgParams params_;
  CpgState state_;
  CpgOutput output_;
};

}  // namespace neurohex::cpg
