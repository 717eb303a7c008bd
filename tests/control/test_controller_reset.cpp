// Controller::reset() and copies: a reset controller walks exactly as a newly built one with the
// same weights and reservoir state, and a copy walks exactly as the original.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "neurohex/control/controller.hpp"
#include "neurohex/control/weights_file.hpp"

namespace neurohex::control {
namespace {

/// Each foot is loaded when the CPG said stance two steps ago (a synthetic robot).
class Feet {
 public:
  SensorFrame frame(const std::array<bool, kLegCount>& stance) {
    history_.push_back(stance);
    if (history_.size() > 3) history_.pop_front();
    SensorFrame f;
    for (std::size_t i = 0; i < kLegCount; ++i) f.foot_contact[i] = history_.front()[i] ? 1.0 : 0.0;
    return f;
  }

 private:
  std::deque<std::array<bool, kLegCount>> history_;
};

struct Trace {
  std::vector<MotorCommand> commands;
  std::vector<double> predictions;  ///< leg R1's ŷ
};

/// `steps` steps of the controller on the synthetic feet, from the stand.
Trace walk(Controller& c, int steps) {
  Feet feet;
  std::array<bool, kLegCount> stance{};
  stance.fill(true);
  Trace t;
  for (int i = 0; i < steps; ++i) {
    t.commands.push_back(c.step(feet.frame(stance)));
    t.predictions.push_back(c.telemetry().legs[0].fm.prediction);
    stance = c.cpg_output().stance;
  }
  return t;
}

void expect_same(const Trace& a, const Trace& b) {
  ASSERT_EQ(a.commands.size(), b.commands.size());
  for (std::size_t s = 0; s < a.commands.size(); ++s) {
    ASSERT_EQ(a.commands[s].target_rad, b.commands[s].target_rad) << "step " << s;
    ASSERT_EQ(a.predictions[s], b.predictions[s]) << "step " << s;
  }
}

/// A controller whose networks learned for a while (reservoir state ≠ 0), loaded back from its
/// weights file text as the CLI loads it.
Controller loaded_controller(cpg::Gait gait) {
  ControllerParams p;
  Controller learner(p, gait, 11);
  walk(learner, 400);
  const auto text = weights_to_json(learner.network_ptrs(), "{}");
  return Controller(p, gait, forward_models(p.forward_model, weights_from_json(text, "test")));
}

constexpr int kSteps = 450;  // past the integrators' warm-up: the reflexes act

TEST(ControllerReset, ResetWalksAsANewControllerWithTheSameWeights) {
  for (const auto gait : kTrainedGaits) {
    const Controller fresh = loaded_controller(gait);
    Controller reference = fresh;
    const Trace expected = walk(reference, kSteps);
    Controller c = fresh;
    for (int episode = 0; episode < 3; ++episode) {
      walk(c, 100 + 50 * episode);  // a partial episode, then a reset
      c.reset();
      expect_same(expected, walk(c, kSteps));
      c.reset();
    }
  }
}

TEST(ControllerReset, KeepsTheReservoirStateItWasBuiltWith) {
  Controller c = loaded_controller(cpg::Gait::Tetrapod);
  const Eigen::VectorXd x0 = c.models()[0].network().reservoir().state();
  ASSERT_GT(x0.norm(), 0.0) << "the test needs a non-zero stored state";
  walk(c, 50);
  ASSERT_NE(c.models()[0].network().reservoir().state(), x0);
  c.reset();
  EXPECT_EQ(c.models()[0].network().reservoir().state(), x0);
  EXPECT_EQ(c.state().cpg.steps, 0);
  EXPECT_FALSE(c.state().has_last_command);
}

TEST(ControllerReset, KeepsLearnedWeightsAndTheLearningSwitch) {
  ControllerParams p;
  Controller c(p, cpg::Gait::Wave, 3);
  ASSERT_TRUE(c.learning());
  const auto before = c.readouts();
  walk(c, 300);
  const auto learned = c.readouts();
  ASSERT_NE(learned[0], before[0]) << "the readout learned";
  c.reset();
  EXPECT_TRUE(c.learning());
  EXPECT_EQ(c.readouts()[0], learned[0]);
}

TEST(ControllerReset, ACopyWalksAsTheOriginal) {
  Controller a = loaded_controller(cpg::Gait::Caterpillar);
  walk(a, 200);
  Controller b = a;  // mid-walk: state and weights copied
  expect_same(walk(a, 300), walk(b, 300));
}

}  // namespace
}  // namespace neurohex::control
