// The novelty gate on synthetic foot-error signals: a brief, feature-like burst keeps it
// closed; a persistent step change opens it, and it closes once the prediction fits again.
#include <gtest/gtest.h>

#include <random>

#include "neurohex/control/novelty_gate.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::control {
namespace {

constexpr int kStride = 40;  // steps per stride (tetrapod-like at 27 Hz)
constexpr int kStance = 24;

struct Walk {
  NoveltyGateParams params = [] {
    NoveltyGateParams p;
    p.enabled = true;
    return p;
  }();
  NoveltyGateState state;
  std::mt19937_64 rng{7};
  std::normal_distribution<double> noise{0.0, 0.05};
  long step = 0;
  int openings = 0;
  long first_open = -1;
  long last_close = -1;
  bool was_open = false;

  /// Half the swing of d (stance/swing levels ±this around their mean); the healthy signal's.
  double swing = 0.85;
  /// How many of the other legs' gates are open (recruitment).
  int others_open = 0;

  bool stance() const { return step % kStride < kStance; }
  /// One step with the error `e` (plus healthy noise); returns whether the gate is open.
  bool feed(double e) {
    // d: a stance/swing square wave (−1 / +0.7 when healthy), as the foot signal.
    const double d = -0.15 + (stance() ? -swing : swing);
    const auto out = novelty_gate_step(params, state, {stance(), e + noise(rng), d, others_open});
    if (out.opened) {
      ++openings;
      if (first_open < 0) first_open = step;
    }
    if (was_open && !out.open) last_close = step;
    was_open = out.open;
    ++step;
    return out.open;
  }
  long stride() const { return step / kStride; }
};

TEST(NoveltyGate, HealthyWalkStaysClosed) {
  Walk w;
  for (int t = 0; t < 100 * kStride; ++t) EXPECT_FALSE(w.feed(0.0));
  EXPECT_EQ(w.openings, 0);
}

TEST(NoveltyGate, GapLikeBurstKeepsItClosed) {
  Walk w;
  // Four strides of lost ground in stance (e → +1 as at a gap, the searching reflex's case),
  // then ground again.
  for (int t = 0; t < 20 * kStride; ++t) w.feed(0.0);
  for (int t = 0; t < 4 * kStride; ++t) w.feed(w.stance() ? 1.0 : 0.0);
  for (int t = 0; t < 40 * kStride; ++t) w.feed(0.0);
  EXPECT_EQ(w.openings, 0);
}

TEST(NoveltyGate, HitsInSwingAndStepsKeepItClosed) {
  Walk w;
  // A hit in swing every few strides (e → −1 in swing), a step up and down (a few strides of
  // early and late contact) — all shorter than the gate's window.
  for (int rep = 0; rep < 10; ++rep) {
    for (int t = 0; t < 3 * kStride; ++t) w.feed(0.0);
    for (int t = 0; t < kStride; ++t) w.feed(w.stance() ? 0.0 : -1.0);
    for (int t = 0; t < 2 * kStride; ++t) w.feed(w.stance() ? 0.4 : -0.6);
  }
  EXPECT_EQ(w.openings, 0);
}

TEST(NoveltyGate, IrregularPersistentMismatchKeepsItClosed) {
  Walk w;
  // Large errors every stride, but of changing sign and shape (rough ground): not regular.
  std::uniform_real_distribution<double> level(-1.0, 1.0);
  for (int s = 0; s < 60; ++s) {
    const double a = level(w.rng), b = level(w.rng);
    for (int t = 0; t < kStride; ++t) w.feed(w.stance() ? a : b);
  }
  EXPECT_EQ(w.openings, 0);
}

TEST(NoveltyGate, IrregularMismatchOpensWhenMostOtherLegsAreOpen) {
  // Recruitment: the same irregular mismatch as above opens the gate once enough of the other
  // legs' gates are open (a change of the whole body), and only then.
  std::uniform_real_distribution<double> level(-1.0, 1.0);
  for (const int others : {0, 3, 4, 5}) {
    Walk w;
    w.params.recruit_open_legs = 4;
    w.others_open = others;
    for (int s = 0; s < 12; ++s) {
      const double a = level(w.rng), b = level(w.rng);
      for (int t = 0; t < kStride; ++t) w.feed(w.stance() ? a : b);
    }
    const bool recruited = others >= w.params.recruit_open_legs;
    EXPECT_EQ(w.openings > 0, recruited) << others << " other gates open";
    if (recruited) {
      EXPECT_LE(w.first_open / kStride, w.params.open_strides + 1);
    }
  }
  Walk off;  // recruitment off (0): never without the regularity test
  off.params.recruit_open_legs = 0;
  off.others_open = 5;
  for (int s = 0; s < 12; ++s) {
    const double a = level(off.rng), b = level(off.rng);
    for (int t = 0; t < kStride; ++t) off.feed(off.stance() ? a : b);
  }
  EXPECT_EQ(off.openings, 0);
}

TEST(NoveltyGate, StepChangeInGainOpensAndClosesWhenThePredictionFits) {
  Walk w;
  for (int t = 0; t < 20 * kStride; ++t) w.feed(0.0);
  // The foot sensor now reads half the force: in stance d sits 0.7 higher than predicted.
  // While the gate is open a learner removes the offset (time constant 40 steps).
  double learned = 0.0;
  const long onset = w.step;
  for (int t = 0; t < 60 * kStride; ++t) {
    const bool st = w.stance();
    const double e = st ? 0.7 - learned : 0.0;
    if (w.feed(e) && st) learned += (0.7 - learned) / 40.0;
  }
  ASSERT_EQ(w.openings, 1);
  const long open_after = (w.first_open - onset) / kStride;
  EXPECT_GE(open_after, w.params.open_strides - 1);
  EXPECT_LE(open_after, w.params.open_strides + 1);
  ASSERT_GT(w.last_close, w.first_open);
  EXPECT_LT((w.last_close - w.first_open) / kStride, 10);
  EXPECT_FALSE(w.state.open);
  EXPECT_NEAR(learned, 0.7, 0.05);
}

TEST(NoveltyGate, SmallMismatchOfAWeakSignalOpensIt) {
  // Soft ground: the foot signal's swing shrinks (std ≈ 0.3) and every stride's error has the
  // same shape, but its RMS (≈ 0.17) stays below open_rms: mismatched only against the signal's
  // own variation (NRMSE ≈ 0.55), and the gate must open on that.
  Walk w;
  w.swing = 0.3;
  for (int t = 0; t < 10 * kStride; ++t) w.feed(0.0);
  EXPECT_EQ(w.openings, 0);
  for (int t = 0; t < 20 * kStride; ++t) w.feed(w.stance() ? -0.1 : -0.25);
  EXPECT_GE(w.openings, 1);
  ASSERT_GE(w.first_open, 0);
  const auto& last = w.state.history[static_cast<std::size_t>((w.state.head + kMaxGateStrides - 1) %
                                                              kMaxGateStrides)];
  EXPECT_LT(last.rms, w.params.open_rms);  // the absolute test alone would not have opened it
  EXPECT_GT(last.nrmse, w.params.open_nrmse);
}

TEST(NoveltyGate, UnlearnableMismatchClosesAfterMaxOpenStrides) {
  Walk w;
  for (int t = 0; t < 200 * kStride; ++t) w.feed(w.stance() ? 0.7 : 0.0);
  EXPECT_GE(w.openings, 2);  // opens, gives up after max_open_strides, opens again later
  EXPECT_LE(w.openings, 200 / (w.params.open_strides + w.params.max_open_strides) + 1);
}

TEST(NoveltyGate, BadParamsNameTheKey) {
  NoveltyGateParams p;
  p.close_nrmse = -0.1;
  EXPECT_THROW(p.validate("agent.gate"), InputError);
  try {
    p.validate("agent.gate");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("close_nrmse"), std::string::npos);
  }
}

}  // namespace
}  // namespace neurohex::control
