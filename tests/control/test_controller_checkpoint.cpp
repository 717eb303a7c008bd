// Controller checkpoints: a controller restored from a checkpoint walks on bit for bit as the
// one that took it, and a checkpoint that does not fit is refused with InputError without
// changing the controller.
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <string>
#include <vector>

#include "../support/input_error.hpp"
#include "neurohex/control/controller.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

using test::input_error_of;

constexpr std::uint64_t kSeed = 11;
constexpr std::uint64_t kOtherSeed = 12;  ///< the fresh controller's own reservoirs differ
constexpr int kBefore = 300;              ///< steps before the checkpoint
constexpr int kAfter = 300;               ///< steps compared after it
/// The synthetic feet load this many steps after the CPG said stance.
constexpr std::size_t kFootLagSteps = 2;
/// An obstacle in front from this step on (the climbing backbone control reacts).
constexpr long kObstacleFromStep = 350;
constexpr double kObstacleRange = 0.6;  ///< range signal of the obstacle [0, 1]

/// A synthetic robot: each foot is loaded when the CPG said stance kFootLagSteps steps ago;
/// the range sensors see an obstacle from kObstacleFromStep on. A value: copying it copies
/// where it is.
class Body {
 public:
  SensorFrame frame() {
    history_.push_back(stance_);
    if (history_.size() > kFootLagSteps + 1) history_.pop_front();
    SensorFrame f;
    for (std::size_t i = 0; i < kLegCount; ++i) f.foot_contact[i] = history_.front()[i] ? 1.0 : 0.0;
    if (step_ >= kObstacleFromStep) f.range = {kObstacleRange, kObstacleRange};
    ++step_;
    return f;
  }
  void commanded(const Controller& c) { stance_ = c.cpg_output().stance; }

 private:
  std::deque<std::array<bool, kLegCount>> history_;
  std::array<bool, kLegCount> stance_ = all_stance();
  long step_ = 0;

  static std::array<bool, kLegCount> all_stance() {
    std::array<bool, kLegCount> s{};
    s.fill(true);
    return s;
  }
};

/// Everything a step shows: the command and each leg's prediction, error and drive.
struct Trace {
  std::vector<MotorCommand> commands;
  std::vector<double> signals;
};

Trace walk(Controller& c, Body& body, int steps) {
  Trace t;
  for (int i = 0; i < steps; ++i) {
    t.commands.push_back(c.step(body.frame()));
    body.commanded(c);
    for (const auto& leg : c.telemetry().legs) {
      t.signals.insert(t.signals.end(),
                       {leg.fm.prediction, leg.fm.filtered_error, leg.drive, leg.elevation});
    }
    t.signals.push_back(c.telemetry().bj_command);
  }
  return t;
}

void expect_same(const Trace& a, const Trace& b) {
  ASSERT_EQ(a.commands.size(), b.commands.size());
  for (std::size_t s = 0; s < a.commands.size(); ++s) {
    ASSERT_EQ(a.commands[s].target_rad, b.commands[s].target_rad) << "step " << s;
  }
  ASSERT_EQ(a.signals.size(), b.signals.size());
  for (std::size_t i = 0; i < a.signals.size(); ++i) ASSERT_EQ(a.signals[i], b.signals[i]) << i;
}

ControllerParams gated_params() {
  ControllerParams p;
  p.gate.enabled = true;
  return p;
}

TEST(ControllerCheckpoint, RestoredControllerWalksOnBitForBit) {
  for (const bool gate : {false, true}) {
    const ControllerParams p = gate ? gated_params() : ControllerParams{};
    for (const auto gait : kTrainedGaits) {
      SCOPED_TRACE(std::string(cpg::gait_name(gait)) + (gate ? " with the novelty gate" : ""));
      Controller original(p, gait, kSeed);  // learning
      Body body;
      walk(original, body, kBefore);
      const ControllerCheckpoint saved = original.checkpoint();
      Body body_at_save = body;
      const Trace expected = walk(original, body, kAfter);

      Controller fresh(p, gait, kOtherSeed);
      fresh.restore(saved);
      Body b1 = body_at_save;
      expect_same(walk(fresh, b1, kAfter), expected);
      EXPECT_EQ(fresh.learning(), original.learning());

      Controller built = Controller::from_checkpoint(saved);
      Body b2 = body_at_save;
      expect_same(walk(built, b2, kAfter), expected);

      // reset() of the restored controller goes back to the original's start states
      Controller reset_original = original;
      reset_original.reset();
      fresh.reset();
      Body b3, b4;
      expect_same(walk(fresh, b3, kAfter), walk(reset_original, b4, kAfter));
    }
  }
}

TEST(ControllerCheckpoint, WithoutTheRestoreTheFreshControllerDiffers) {
  // The test above can fail: another controller does not walk the same path by itself.
  Controller original(ControllerParams{}, cpg::Gait::Tetrapod, kSeed);
  Body body;
  walk(original, body, kBefore);
  Body body_at_save = body;
  const Trace expected = walk(original, body, kAfter);
  Controller fresh(ControllerParams{}, cpg::Gait::Tetrapod, kOtherSeed);
  const Trace other = walk(fresh, body_at_save, kAfter);
  EXPECT_NE(other.signals, expected.signals);
}

/// restore(bad) throws InputError naming `expected`, and `target` walks on as its copy does.
void expect_refused(const Controller& target, const ControllerCheckpoint& bad,
                    const std::string& expected) {
  Controller refused = target;
  const std::string message = input_error_of([&] { refused.restore(bad); }, "(no error)");
  EXPECT_NE(message.find(expected), std::string::npos) << message;
  Controller untouched = target;
  Body b1, b2;
  expect_same(walk(refused, b1, kAfter), walk(untouched, b2, kAfter));
}

constexpr int kSmallReservoir = 12;
constexpr int kOutOfRange = 1000;  ///< an index no buffer has

TEST(ControllerCheckpoint, RestoreRefusesACheckpointThatDoesNotFit) {
  const ControllerParams p;
  Controller target(p, cpg::Gait::Tetrapod, kSeed);
  Body body;
  walk(target, body, kBefore);
  const ControllerCheckpoint good = target.checkpoint();

  ControllerParams small = p;
  small.forward_model.esn.reservoir.size = kSmallReservoir;
  expect_refused(target, Controller(small, cpg::Gait::Tetrapod, kSeed).checkpoint(), "leg R1");

  ControllerCheckpoint bad = good;
  bad.models[kLegCount - 1].network.reservoir.state.resize(kSmallReservoir);  // the last leg
  expect_refused(target, bad, "leg L3");

  bad = good;
  bad.start_reservoir_states[2].resize(kSmallReservoir);
  expect_refused(target, bad, "start state");

  bad = good;
  bad.gait = static_cast<cpg::Gait>(kOutOfRange);
  expect_refused(target, bad, "gait");
  EXPECT_THROW(Controller::from_checkpoint(bad), InputError);

  bad = good;
  bad.state.gates[0].head = kOutOfRange;
  expect_refused(target, bad, "novelty gate head");

  bad = good;
  bad.state.climb.delay_head = -1;
  expect_refused(target, bad, "climbing delay head");

  bad = good;
  bad.models[0].state.history_head = kOutOfRange;
  expect_refused(target, bad, "template buffer position");

  bad = good;
  bad.params.forward_model.esn.rls.beta = -1.0;
  expect_refused(target, bad, "controller checkpoint");
}

TEST(ControllerCheckpoint, FromCheckpointBuildsNetworksOfTheSavedShape) {
  ControllerParams small;
  small.forward_model.esn.reservoir.size = kSmallReservoir;
  Controller c(small, cpg::Gait::Wave, kSeed);
  Body body;
  walk(c, body, kBefore);
  ControllerCheckpoint saved = c.checkpoint();
  saved.params.forward_model.esn.reservoir.size =
      ControllerParams{}.forward_model.esn.reservoir.size;
  // The networks' shapes come from their own checkpoints, not from the controller's params.
  const Controller built = Controller::from_checkpoint(saved);
  EXPECT_EQ(built.models()[0].network().size(), kSmallReservoir);
}

}  // namespace
}  // namespace neurohex::control
