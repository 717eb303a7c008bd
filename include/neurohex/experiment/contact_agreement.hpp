#pragma once
/// @file contact_agreement.hpp
/// How well the measured foot contact follows the commanded stance/swing flag.
///
/// A (step, leg) pair agrees when "the foot signal f ≥ threshold" equals "the CPG says stance".
/// Lift-off and touchdown lag the command, so the flag at step t is compared with the foot
/// signal at t + lag, for every lag 0…max_lag; the best lag is reported with its fraction.
/// Threshold [choose]: 0.25, i.e. a quarter of the mean per-leg load m·g/6 — the middle legs
/// carry only ≈ 0.5 F_ref when all six feet are down, so 0.5 would call them "in the air".
#include <array>
#include <vector>

#include "neurohex/robot.hpp"

namespace neurohex::experiment {

/// Result of the comparison.
struct ContactAgreement {
  int best_lag_steps = 0;               ///< lag with the highest agreement
  double best_fraction = 0.0;           ///< agreement at that lag
  double zero_lag_fraction = 0.0;       ///< agreement at lag 0
  std::vector<double> fraction_by_lag;  ///< index = lag
};

/// Everything a ContactAgreementMeter collected (plain data, for checkpoints):
/// ContactAgreementMeter::checkpoint() takes it, ContactAgreementMeter::restore() puts it back.
struct ContactAgreementCheckpoint {
  double threshold = 0.0;                            ///< foot signal that counts as loaded
  std::vector<std::array<bool, kLegCount>> stance;   ///< stance flags, one row per step
  std::vector<std::array<bool, kLegCount>> contact;  ///< loaded feet, one row per step
};

/// Collects the two signals during a run and compares them.
class ContactAgreementMeter {
 public:
  explicit ContactAgreementMeter(double threshold, long reserve_steps = 0);
  /// One control step: the stance flags that produced the command and the foot signal measured
  /// after it.
  void add(const std::array<bool, kLegCount>& stance, const std::array<double, kLegCount>& foot);
  /// Agreement over the recorded steps after `skip` warm-up steps, lags 0…max_lag.
  ContactAgreement result(int max_lag, long skip = 0) const;

  /// A copy of the threshold and every recorded step.
  ContactAgreementCheckpoint checkpoint() const;
  /// Puts a checkpoint back: after restore(c), the same add() calls give the same result()
  /// as the meter that took `c`. Throws InputError (and changes nothing) unless check(c).
  void restore(const ContactAgreementCheckpoint& c);
  /// Throws InputError unless the threshold is finite and there are as many stance rows as
  /// contact rows.
  void check(const ContactAgreementCheckpoint& c) const;

 private:
  double threshold_;
  std::vector<std::array<bool, kLegCount>> stance_;
  std::vector<std::array<bool, kLegCount>> contact_;
};

}  // namespace neurohex::experiment
