#pragma once
/// @file evaluate.hpp
/// The forward-model evaluation protocol on a user's own series: train a fresh
/// network online, one step at a time, on the first part of (input, target); freeze it; run it
/// on the rest and score the held-out part.
///
/// @code
///   auto in = neurohex::read_series("InputData_4000.txt");
///   auto tg = neurohex::read_series("TargetData_4000.txt");
///   auto r = neurohex::reservoir::evaluate_split(EsnParams{}, /*seed=*/1, in, tg, 0.8);
///   // r.nrmse ≈ 0.1, r.predictions holds the held-out predictions
/// @endcode
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "neurohex/reservoir/esn.hpp"
#include "neurohex/reservoir/params.hpp"

namespace neurohex::reservoir {

/// RMSE(prediction, target) / standard deviation of target (population). Throws InputError
/// when the sizes differ or the series is empty; returns +inf when the target is constant.
double nrmse(std::span<const double> prediction, std::span<const double> target);

/// The outcome of one evaluation.
struct SplitResult {
  double nrmse = 0.0;               ///< on the held-out part
  double us_per_step = 0.0;         ///< mean wall time of one online training step (µs)
  std::size_t train_steps = 0;      ///< number of training steps
  std::vector<double> predictions;  ///< held-out predictions, one per held-out step
};

/// Share of a series `fm eval` trains on by default [choose]: the usual 80/20 split.
inline constexpr double kDefaultTrainFraction = 0.8;

/// Number of training steps for a series of `length` and a train fraction in (0, 1): at least
/// one step on either side. Throws InputError naming --train-fraction otherwise.
std::size_t train_length(std::size_t length, double train_fraction);

/// Builds Esn(params, 1 input, 1 output, seed), trains it online on the first train_length()
/// steps, freezes it and predicts the rest. Throws InputError when the series lengths differ
/// (naming both) or are too short. When `model` is given, the trained network is stored there.
SplitResult evaluate_split(const EsnParams& params, std::uint64_t seed,
                           std::span<const double> input, std::span<const double> target,
                           double train_fraction, std::optional<Esn>* model = nullptr);

/// Runs a (frozen or learning) network over an input series and returns its predictions for
/// output 0. The state continues from where it is.
std::vector<double> predict_series(Esn& model, std::span<const double> input, int active = 0);

}  // namespace neurohex::reservoir
