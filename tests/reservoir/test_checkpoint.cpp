// Checkpoints of the reservoir library (Reservoir, RlsReadout, Esn): a network restored from a
// checkpoint continues bit for bit, and a checkpoint that does not fit is refused with
// InputError without changing the network.
#include <gtest/gtest.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

#include "../support/input_error.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/reservoir/esn.hpp"

namespace neurohex::reservoir {
namespace {

using test::input_error_of;

constexpr int kOutputs = 3;
constexpr std::uint64_t kSeed = 21;
constexpr std::uint64_t kOtherSeed = 22;  ///< the fresh network's own weights differ
constexpr int kBefore = 120;              ///< steps before the checkpoint
constexpr int kAfter = 250;               ///< steps compared after it
constexpr long long kWarmup = 200;        ///< IP ends between the two (IP and RLS both covered)
constexpr int kStepsPerGait = 40;         ///< the active output changes every 40 steps

double input_at(int t) {
  return std::sin(0.2 * t) + 0.3 * std::sin(0.07 * t);
}
double target_at(int gait, int t) {
  const double u = input_at(t - 2);
  return gait == 0 ? u : (gait == 1 ? -u : u * u - 0.5);
}

/// Everything a step shows: each output, the gated prediction and the reservoir state.
struct Trace {
  std::vector<double> values;
};

/// Steps t = start … start + steps − 1 of the online protocol (step, predict, train).
Trace run(Esn& esn, int start, int steps) {
  Trace trace;
  for (int t = start; t < start + steps; ++t) {
    const int gait = (t / kStepsPerGait) % kOutputs;
    esn.step(input_at(t));
    trace.values.push_back(esn.predict(gait));
    for (int j = 0; j < kOutputs; ++j) trace.values.push_back(esn.output(j));
    for (const double x : esn.reservoir().state()) trace.values.push_back(x);
    esn.train(gait, target_at(gait, t));
  }
  return trace;
}

void expect_same(const Trace& a, const Trace& b) {
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) ASSERT_EQ(a.values[i], b.values[i]) << i;
}

struct Variant {
  std::string name;
  ReadoutMode mode;
  IpSchedule schedule;
  InputFilter filter;
  ForgettingMode forgetting;
  double regularization;
  double max_covariance_ratio = RlsParams{}.max_covariance_ratio;
};

void PrintTo(const Variant& v, std::ostream* os) {
  *os << v.name;
}

EsnParams params_of(const Variant& v) {
  EsnParams p;
  p.readout.mode = v.mode;
  p.ip.schedule = v.schedule;
  p.ip.warmup_steps = kWarmup;
  p.reservoir.input_filter = v.filter;
  p.rls.forgetting_mode = v.forgetting;
  p.rls.regularization = v.regularization;
  p.rls.max_covariance_ratio = v.max_covariance_ratio;
  return p;
}

constexpr double kRegularization = 1e-3;
/// ρ_max = the initial ρ: the anti-wind-up guard clips every ≈ 69 updates, so its bounds matter.
constexpr double kTightCovarianceRatio = 1.0;

class EsnCheckpointTest : public ::testing::TestWithParam<Variant> {};

TEST_P(EsnCheckpointTest, RestoredNetworkContinuesBitForBit) {
  const EsnParams p = params_of(GetParam());
  Esn original(p, 1, kOutputs, kSeed);
  run(original, 0, kBefore);
  const EsnCheckpoint saved = original.checkpoint();
  const Trace expected = run(original, kBefore, kAfter);

  Esn fresh(p, 1, kOutputs, kOtherSeed);
  fresh.restore(saved);
  EXPECT_EQ(fresh.seed(), kSeed);
  expect_same(run(fresh, kBefore, kAfter), expected);

  Esn built = Esn::from_checkpoint(saved);
  expect_same(run(built, kBefore, kAfter), expected);

  original.restore(saved);  // the original goes back in time, too
  expect_same(run(original, kBefore, kAfter), expected);
}

TEST_P(EsnCheckpointTest, WithoutTheRestoreTheFreshNetworkDiffers) {
  // The test above can fail: a fresh network of another seed does not walk the same path.
  const EsnParams p = params_of(GetParam());
  Esn original(p, 1, kOutputs, kSeed);
  run(original, 0, kBefore);
  const Trace expected = run(original, kBefore, kAfter);
  Esn fresh(p, 1, kOutputs, kOtherSeed);
  EXPECT_NE(run(fresh, kBefore, kAfter).values, expected.values);
}

INSTANTIATE_TEST_SUITE_P(
    Modes, EsnCheckpointTest,
    ::testing::Values(
        Variant{"gated_warmup_median3_regularised", ReadoutMode::Gated, IpSchedule::Warmup,
                InputFilter::Median3, ForgettingMode::Exponential, kRegularization},
        Variant{"papersum_warmupfirst", ReadoutMode::PaperSum, IpSchedule::WarmupFirst,
                InputFilter::Median3, ForgettingMode::Exponential, 0.0},
        Variant{"gated_always_unfiltered_directional", ReadoutMode::Gated, IpSchedule::Always,
                InputFilter::None, ForgettingMode::Directional, 0.0},
        Variant{"gated_guarded", ReadoutMode::Gated, IpSchedule::Warmup, InputFilter::Median3,
                ForgettingMode::Exponential, 0.0, kTightCovarianceRatio}),
    [](const auto& p) { return p.param.name; });

/// Every value of a checkpoint, in order (for "nothing changed").
std::vector<double> flatten(const EsnCheckpoint& c) {
  std::vector<double> out = {static_cast<double>(c.learning_steps),
                             static_cast<double>(c.filtered_samples),
                             static_cast<double>(c.readout.next_coordinate)};
  const auto add = [&](const Eigen::MatrixXd& m) {
    out.insert(out.end(), m.data(), m.data() + m.size());
  };
  add(c.filter_history);
  for (const auto* m : {&c.reservoir.input_weights, &c.reservoir.weights}) add(*m);
  for (const auto* v : {&c.reservoir.state, &c.reservoir.net_input, &c.reservoir.activation,
                        &c.reservoir.gain, &c.reservoir.bias}) {
    add(*v);
  }
  add(c.readout.weights);
  for (const auto& m : c.readout.covariances) add(m);
  out.insert(out.end(), c.readout.eigenvalue_bounds.begin(), c.readout.eigenvalue_bounds.end());
  return out;
}

/// restore(bad) throws InputError naming `expected`, and `target` is as before.
void expect_refused(Esn& target, const EsnCheckpoint& bad, const std::string& expected) {
  const std::vector<double> before = flatten(target.checkpoint());
  const std::string message = input_error_of([&] { target.restore(bad); }, "(no error)");
  EXPECT_NE(message.find(expected), std::string::npos) << message;
  EXPECT_EQ(flatten(target.checkpoint()), before);
}

constexpr int kSmallSize = 10;

TEST(EsnCheckpoint, RestoreRefusesACheckpointOfAnotherShape) {
  const EsnParams p = params_of({"", ReadoutMode::Gated, IpSchedule::Warmup, InputFilter::Median3,
                                 ForgettingMode::Exponential, 0.0});
  Esn target(p, 1, kOutputs, kSeed);
  run(target, 0, kBefore);

  EsnParams small = p;
  small.reservoir.size = kSmallSize;
  expect_refused(target, Esn(small, 1, kOutputs, kSeed).checkpoint(), "neurons");
  expect_refused(target, Esn(p, 2, kOutputs, kSeed).checkpoint(), "input filter's history");
  expect_refused(target, Esn(p, 1, kOutputs - 1, kSeed).checkpoint(), "W_out");

  EsnParams shared = p;  // one ρ for all outputs instead of one per output
  shared.readout.mode = ReadoutMode::PaperSum;
  expect_refused(target, Esn(shared, 1, kOutputs, kSeed).checkpoint(), "covariances");

  EsnCheckpoint bad = target.checkpoint();
  bad.readout.next_coordinate = p.reservoir.size;
  expect_refused(target, bad, "regularisation coordinate");

  bad = target.checkpoint();
  bad.reservoir.bias.resize(kSmallSize);  // the last part checked: nothing before it changes
  expect_refused(target, bad, "IP bias");

  bad = target.checkpoint();
  bad.filtered_samples = -1;
  expect_refused(target, bad, "filtered_samples");

  bad = target.checkpoint();
  bad.readout.params.beta = -1.0;
  expect_refused(target, bad, "beta");
}

TEST(EsnCheckpoint, FromCheckpointTakesAnyShapeAndRefusesAnInconsistentOne) {
  EsnParams p;
  p.reservoir.size = kSmallSize;
  Esn small(p, 2, 1, kSeed);
  const Esn built = Esn::from_checkpoint(small.checkpoint());
  EXPECT_EQ(built.size(), kSmallSize);
  EXPECT_EQ(built.inputs(), 2);
  EXPECT_EQ(built.outputs(), 1);

  EsnCheckpoint bad = small.checkpoint();
  bad.readout.weights.resize(1, kSmallSize + 1);
  EXPECT_THROW(Esn::from_checkpoint(bad), InputError);
}

TEST(ReservoirCheckpoint, RestoreRefusesAnotherSizeAndKeepsTheState) {
  ReservoirParams p;
  Reservoir r(p, 1, kSeed);
  const double u = 0.5;
  r.step(std::span<const double>(&u, 1));
  const Eigen::VectorXd x = r.state();
  ReservoirParams small = p;
  small.size = kSmallSize;
  const std::string message =
      input_error_of([&] { r.restore(Reservoir(small, 1, kSeed).checkpoint()); });
  EXPECT_NE(message.find("neurons"), std::string::npos) << message;
  EXPECT_EQ(r.state(), x);
}

}  // namespace
}  // namespace neurohex::reservoir
