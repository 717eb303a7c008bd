#include "neurohex/reservoir/esn.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "neurohex/core/error.hpp"

namespace neurohex::reservoir {
namespace {

/// A toy "gait": the target is a gait-specific function of a periodic input.
double input_at(int t) {
  return std::sin(0.2 * t);
}
double target_at(int gait, int t) {
  const double u = input_at(t - 2);
  return gait == 0 ? u : (gait == 1 ? -u : u * u - 0.5);
}

double error_on(Esn& esn, int gait, int start, int steps) {
  double sq = 0.0;
  for (int t = start; t < start + steps; ++t) {
    esn.step(input_at(t));
    const double e = esn.predict(gait) - target_at(gait, t);
    sq += e * e;
  }
  return std::sqrt(sq / steps);
}

void train_gait(Esn& esn, int gait, int start, int steps) {
  for (int t = start; t < start + steps; ++t) {
    esn.step(input_at(t));
    esn.train(gait, target_at(gait, t));
  }
}

TEST(Esn, GatedReadoutPredictsEveryGaitAfterSequentialTraining) {
  EsnParams p;
  p.readout.mode = ReadoutMode::Gated;
  Esn esn(p, 1, 3, 9);
  int t = 0;
  for (int g = 0; g < 3; ++g, t += 2500) train_gait(esn, g, t, 2500);
  esn.set_learning(false);
  for (int g = 0; g < 3; ++g, t += 300) EXPECT_LT(error_on(esn, g, t, 300), 0.05) << "gait " << g;
}

TEST(EsnPaperProtocol, LaterTrainingPushesEarlierOutputsTowardZero) {
  EsnParams p;
  p.readout.mode = ReadoutMode::PaperSum;
  Esn esn(p, 1, 3, 9);
  train_gait(esn, 0, 0, 2500);
  train_gait(esn, 1, 2500, 2500);
  esn.set_learning(false);
  // The prediction (sum of outputs) fits the active gait ...
  EXPECT_LT(error_on(esn, 1, 5000, 300), 0.05);
  // ... while output 0 was trained toward 0 and no longer predicts gait 0 (the paper stores
  // weight snapshots per gait to hide this; the gated readout does not need them).
  double sq = 0.0;
  for (int t = 5300; t < 5600; ++t) {
    esn.step(input_at(t));
    sq += esn.output(0) * esn.output(0);
  }
  EXPECT_LT(std::sqrt(sq / 300.0), 0.05);
}

TEST(Esn, LearningOffFreezesEverything) {
  EsnParams p;
  p.ip.rule = IpRule::Weibull;
  p.ip.schedule = IpSchedule::Always;
  Esn esn(p, 1, 2, 1);
  train_gait(esn, 0, 0, 100);
  esn.set_learning(false);
  const Eigen::MatrixXd w = esn.readout().weights();
  const Eigen::VectorXd a = esn.reservoir().gain();
  train_gait(esn, 0, 100, 100);
  EXPECT_EQ(esn.readout().weights(), w);
  EXPECT_EQ(esn.reservoir().gain(), a);
  EXPECT_EQ(esn.learning_steps(), 100);
}

TEST(Esn, IpWarmupRunsOnlyForItsSteps) {
  EsnParams p;
  p.ip.rule = IpRule::Weibull;
  p.ip.schedule = IpSchedule::Warmup;
  p.ip.warmup_steps = 50;
  Esn esn(p, 1, 1, 2);
  train_gait(esn, 0, 0, 50);
  const Eigen::VectorXd a = esn.reservoir().gain();
  EXPECT_FALSE(a.isOnes());
  train_gait(esn, 0, 50, 50);
  EXPECT_EQ(esn.reservoir().gain(), a);
}

TEST(Esn, Median3FilterRemovesAOneSampleGlitch) {
  EsnParams with;
  with.reservoir.input_filter = InputFilter::Median3;
  Esn clean(with, 1, 1, 4), glitched(with, 1, 1, 4);
  for (int t = 0; t < 40; ++t) {
    const double u = (t / 10) % 2 == 0 ? -1.0 : 0.8;  // plateaus like the CTr signal
    clean.step(u);
    glitched.step(t == 15 ? 0.2 : u);
  }
  EXPECT_LT((clean.reservoir().state() - glitched.reservoir().state()).norm(), 1e-12);
}

TEST(Esn, SameSeedIsBitIdentical) {
  Esn a(EsnParams{}, 1, 1, 77), b(EsnParams{}, 1, 1, 77);
  train_gait(a, 0, 0, 300);
  train_gait(b, 0, 0, 300);
  EXPECT_EQ(a.readout().weights(), b.readout().weights());
  EXPECT_EQ(a.reservoir().state(), b.reservoir().state());
}

TEST(Esn, RejectsWrongInputCountAndBadParams) {
  Esn esn(EsnParams{}, 2, 1, 1);
  const double u = 0.0;
  EXPECT_THROW(esn.step(std::span<const double>(&u, 1)), InputError);
  Esn two(EsnParams{}, 1, 2, 1);
  EXPECT_THROW(two.predict(2), InputError);
  EXPECT_THROW(two.train(-1, 0.0), InputError);
  EsnParams bad;
  bad.rls.forgetting = 0.0;
  EXPECT_THROW(Esn(bad, 1, 1, 1), InputError);
}

}  // namespace
}  // namespace neurohex::reservoir
