#pragma once
/// @file novelty_gate.hpp
/// The novelty gate of continual learning (docs/adaptation.md): per leg, it decides from the
/// controller's own signals whether the forward model should learn now.
///
/// A brief mismatch between predicted and felt contact — ground missing for a few strides, a
/// hit in swing, a step — is a feature of the terrain: the reflexes must act on it, and the
/// model must not learn it away. A mismatch that persists stride after stride with the same
/// shape is the leg's new normal (a changed sensor, body or ground): the model should learn it,
/// until its prediction fits again.
///
/// Signals (per leg, per step): the CPG's stance flag (the gait phase), the foot signal d and the
/// raw prediction error e = d − ŷ. A stride runs from one swing→stance switch of the stance flag
/// to the next; each stride k gives its RMS error r_k, its NRMSE n_k = r_k / max(std d, std_floor)
/// and its signature s_k = (mean e in stance, mean e in swing).
///
/// Rule:
/// - a stride is **mismatched** when r_k > open_rms or n_k > open_nrmse (large in absolute
///   terms, or large for the leg's own signal);
/// - the last `open_strides` strides are **regular** when the spread of their signatures
///   (RMS distance from their mean) is below `regularity` × the mean signature's length, and
///   the spread of their r_k is below `regularity` × their mean;
/// - the gate **opens** when the last `open_strides` strides are all mismatched and regular, or
///   all mismatched while `recruit_open_legs` of the other legs' gates are open (recruitment: a
///   change of the whole body; the controller passes the count in NoveltyGateInput);
/// - it **closes** after `close_strides` strides in a row with n_k < close_nrmse (the model fits
///   again), or after `max_open_strides` strides open (the mismatch is not learnable: it stops
///   learning rather than chasing it).
/// It never reads the time, the terrain or what changed; recruitment reads only the other
/// gates.
///
/// Allocation-free, plain State, one `novelty_gate_step` per control step (like cpg/).
#include <array>
#include <string>

#include "neurohex/core/fields.hpp"

namespace neurohex::control {

/// Longest stride history the gate keeps.
inline constexpr int kMaxGateStrides = 16;

struct NoveltyGateParams {
  /// Learning governed by the gate (continual learning). Off: learning is as the run sets it
  /// (off with weights, on everywhere with --learn).
  bool enabled = false;
  /// A stride with RMS error above this is mismatched [choose: ≈ 2× the worst healthy leg on
  /// flat ground (RMS ≈ 0.15–0.2 at NRMSE 0.2–0.25), below the 0.45 of the reflex threshold].
  double open_rms = 0.3;
  /// ... or with NRMSE above this: mismatched for the leg's own signal, when its swing is small
  /// [choose: ≈ 1.5–2× a healthy leg's stride NRMSE on flat ground
  /// (0.07–0.14). Soft ground (K 0.05) leaves strides of RMS 0.12–0.19 but NRMSE 0.25–0.35 on
  /// its least-changed legs: without this test they never open (never re-adapted), with 0.25
  /// they open late (30.6 s, seed 1), with 0.2 re-adapted in 28.1 s on seeds 1–5;
  /// docs/adaptation.md].
  double open_nrmse = 0.2;
  /// A stride with NRMSE below this fits [choose: the upper end of a healthy leg's stride NRMSE
  /// on flat ground (0.07–0.14), a dead band below open_nrmse. With 0.2 (= open_nrmse) a payload
  /// of 1.5 kg closed the middle legs' gates with a bias left in early swing: their elevation
  /// reflex then fired 8–18 times a minute to the end and one stride's rolling NRMSE of 0.255
  /// put the re-adaptation at 60.9 s; with 0.15 17.0 s and no event on seeds 1–5, the other
  /// changes, terrains and courses as before; docs/adaptation.md].
  double close_nrmse = 0.15;
  /// Smallest std of d in a stride's NRMSE (a lifted leg's constant d) [choose: ¼ of d's range].
  double std_floor = 0.25;
  /// Mismatched regular strides in a row to open [choose: longer than a leg's gap or step
  /// episode (2–4 strides, docs/adaptation.md); 5 strides = 8.8 s caterpillar, 11 s tetrapod,
  /// 14 s wave].
  int open_strides = 5;
  /// Fitting strides in a row to close.
  int close_strides = 3;
  /// Largest stride-to-stride spread, relative to the size, that counts as regular [choose].
  double regularity = 0.35;
  /// Open at most this many strides, then close (an unlearnable mismatch) [choose].
  int max_open_strides = 30;
  /// A stride shorter than this (steps) is phase noise, not a stride: it is merged into the next.
  int min_stride_steps = 6;
  /// When the gate opens, ρ of the leg's RLS readout is reset to this × I (its weights are
  /// kept); 0 = no reset: the readout learns with its trained ρ, as always-on learning does
  /// [choose: 0. The trained ρ is not small — with forgetting 0.99 it is at its steady state in
  /// the directions the walk excites and wound up to the anti-wind-up cap in the others — and a
  /// reset to 10·I slowed the re-adaptation of a halved foot sensor (38.5 s against 24.6 s, seeds
  /// 1–5); 100 re-adapted in 29.4 s but lost the 0.15 m obstacle on 2 of 5 seeds, 0 keeps it on
  /// 5 of 5; docs/adaptation.md].
  double covariance_reset = 0.0;
  /// Recruitment: while at least this many of the other legs have their gate open, a leg opens
  /// after open_strides mismatched strides in a row without the regularity test (a change of
  /// the whole body shows in every leg, but in the least-changed one as an irregular shape);
  /// 0 = off [choose: 4 of the other 5. Soft ground (K 0.05): the least-changed leg's error is
  /// a shape with little mean, often not "regular", and its gate opened 30–40 s after the
  /// others' (re-adaptation 28.1 / 35.8 / 43.7 s with weights of train seeds 1 / 2 / 3); with
  /// 4 (or 3): 18.0 s with all three; the other changes, the four terrains and both courses
  /// as without; docs/adaptation.md].
  int recruit_open_legs = 4;

  void validate(const std::string& where) const;

  NEUROHEX_FIELDS(enabled, open_rms, open_nrmse, close_nrmse, std_floor, open_strides,
                  close_strides, regularity, max_open_strides, min_stride_steps, covariance_reset,
                  recruit_open_legs)
};

/// What one stride left.
struct StrideStats {
  double rms = 0.0;
  double nrmse = 0.0;
  double stance_mean = 0.0;
  double swing_mean = 0.0;
};

struct NoveltyGateState {
  bool open = false;
  bool was_stance = true;
  bool started = false;  ///< a first swing→stance switch was seen (strides are whole)
  // The current stride's sums.
  int steps = 0;
  double sum_sq = 0.0;
  double sum_d = 0.0;
  double sum_d2 = 0.0;
  double sum_stance = 0.0;
  double sum_swing = 0.0;
  int stance_steps = 0;
  int swing_steps = 0;
  // The last strides (ring buffer).
  std::array<StrideStats, kMaxGateStrides> history{};
  int count = 0;  ///< strides in history (≤ kMaxGateStrides)
  int head = 0;   ///< next slot
  int mismatched_run = 0;
  int fitting_run = 0;
  int open_strides = 0;  ///< strides since the gate opened
  long openings = 0;     ///< how often it opened (telemetry)
};

struct NoveltyGateInput {
  bool stance = true;   ///< the CPG's stance flag of the leg
  double error = 0.0;   ///< e = d − ŷ
  double target = 0.0;  ///< d, the foot signal
  int others_open = 0;  ///< how many of the other legs' gates are open (recruitment)
};

struct NoveltyGateOutput {
  bool open = false;
  bool opened = false;      ///< opened in this step (reset the readout's covariance)
  bool stride_end = false;  ///< a stride ended in this step
  StrideStats stride;       ///< the stride that ended (when stride_end)
  bool regular = false;     ///< the last open_strides strides are regular (when stride_end)
};

/// Whether the last `n` strides of `state` are regular (see the file comment).
bool strides_regular(const NoveltyGateParams& params, const NoveltyGateState& state, int n);

NoveltyGateOutput novelty_gate_step(const NoveltyGateParams& params, NoveltyGateState& state,
                                    const NoveltyGateInput& input);

}  // namespace neurohex::control
