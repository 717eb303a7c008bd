#include "neurohex/reservoir/evaluate.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::reservoir {

double nrmse(std::span<const double> prediction, std::span<const double> target) {
  if (prediction.size() != target.size() || target.empty()) {
    throw InputError(
        fmt::format("nrmse: {} predictions for {} targets", prediction.size(), target.size()));
  }
  const double n = static_cast<double>(target.size());
  double mean = 0.0;
  for (const double t : target) mean += t;
  mean /= n;
  double var = 0.0;
  double sq_err = 0.0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    var += (target[i] - mean) * (target[i] - mean);
    sq_err += (prediction[i] - target[i]) * (prediction[i] - target[i]);
  }
  if (var == 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(sq_err / var);
}

std::size_t train_length(std::size_t length, double train_fraction) {
  require_in("fm eval", "--train-fraction", train_fraction, 0.0, 1.0, Bounds::Open);
  const auto steps =
      static_cast<std::size_t>(std::floor(train_fraction * static_cast<double>(length)));
  if (steps < 1 || steps >= length) {
    throw InputError(fmt::format(
        "fm eval: --train-fraction {:g} of {} samples leaves no training or no held-out step",
        train_fraction, length));
  }
  return steps;
}

std::vector<double> predict_series(Esn& model, std::span<const double> input, int active) {
  std::vector<double> out;
  out.reserve(input.size());
  for (const double u : input) {
    model.step(u);
    out.push_back(model.predict(active));
  }
  return out;
}

SplitResult evaluate_split(const EsnParams& params, std::uint64_t seed,
                           std::span<const double> input, std::span<const double> target,
                           double train_fraction, std::optional<Esn>* model) {
  if (input.size() != target.size()) {
    throw InputError(
        fmt::format("fm eval: input has {} samples but target has {}; they must be "
                    "equally long",
                    input.size(), target.size()));
  }
  const std::size_t n_train = train_length(input.size(), train_fraction);
  const auto held_out = target.subspan(n_train);
  if (std::all_of(held_out.begin(), held_out.end(),
                  [&](double v) { return v == held_out.front(); })) {
    throw InputError(
        fmt::format("fm eval: the target is constant on the held-out part (from "
                    "line {}), so the NRMSE (RMSE / std) is undefined",
                    n_train + 1));
  }
  Esn esn(params, 1, 1, seed);
  SplitResult result;
  result.train_steps = n_train;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t t = 0; t < n_train; ++t) {
    esn.step(input[t]);
    esn.train(0, target[t]);
  }
  const auto stop = std::chrono::steady_clock::now();
  result.us_per_step = std::chrono::duration<double, std::micro>(stop - start).count() /
                       static_cast<double>(n_train);
  esn.set_learning(false);
  result.predictions = predict_series(esn, input.subspan(n_train));
  result.nrmse = nrmse(result.predictions, target.subspan(n_train));
  if (!std::isfinite(result.nrmse)) {
    throw NumericalError(fmt::format("fm eval: seed {} gave a non-finite NRMSE", seed));
  }
  if (model != nullptr) model->emplace(std::move(esn));
  return result;
}

}  // namespace neurohex::reservoir
