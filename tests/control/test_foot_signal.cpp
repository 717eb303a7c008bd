#include "neurohex/control/foot_signal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

TEST(FootSignal, SignalMapsLoadToMinusOneAndAirToPlusOne) {
  EXPECT_DOUBLE_EQ(contact_to_signal(1.0), -1.0);
  EXPECT_DOUBLE_EQ(contact_to_signal(0.0), 1.0);
  EXPECT_DOUBLE_EQ(contact_to_signal(3.0), -1.0);  // clipped
  EXPECT_DOUBLE_EQ(contact_to_signal(std::numeric_limits<double>::quiet_NaN()), 1.0);
}

TEST(FootSignal, TargetIsFirstOrderLowPass) {
  FootSignalParams p;
  FootSignalState s;
  s.target = -1.0;
  EXPECT_NEAR(foot_target_step(p, s, 0.0), 0.2 * 1.0 + 0.8 * -1.0, 1e-15);
  for (int i = 0; i < 200; ++i) foot_target_step(p, s, 0.0);
  EXPECT_NEAR(s.target, 1.0, 1e-12);
}

TEST(FootSignal, ErrorSignSemantics) {
  FootSignalParams p;
  // Stance expected (prediction −1) but the foot is in the air: positive error (lost ground).
  FootSignalState lost;
  for (int i = 0; i < 50; ++i) {
    foot_target_step(p, lost, 0.0);
    foot_error_step(p, lost, -1.0);
  }
  EXPECT_GT(lost.filtered_error, 0.45);
  // Swing expected (prediction +0.7) but the foot is loaded: negative error (hit something).
  FootSignalState hit;
  hit.target = 0.7;
  for (int i = 0; i < 50; ++i) {
    foot_target_step(p, hit, 1.0);
    foot_error_step(p, hit, 0.7);
  }
  EXPECT_LT(hit.filtered_error, -0.45);
}

TEST(FootSignal, ValidateRejectsRetentionOfOne) {
  FootSignalParams p;
  p.error_retention = 1.0;
  EXPECT_THROW(p.validate("test"), InputError);
}

}  // namespace
}  // namespace neurohex::control
