// An echo state network (neurohex::reservoir) on a time series of your own: it learns online to
// predict a delayed, squashed copy of a noisy two-tone input, then is scored on held-out steps.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include "neurohex/reservoir/esn.hpp"
#include "neurohex/reservoir/evaluate.hpp"

namespace {

constexpr std::size_t kSteps = 3000;
constexpr std::size_t kDelay = 3;       // the target recalls the input 3 steps back
constexpr double kTrainFraction = 0.8;  // train on 80 %, score the rest
constexpr unsigned kNoiseSeed = 7;      // every random choice from an explicit seed
constexpr std::uint64_t kNetworkSeed = 1;

}  // namespace

int main() {
  // Your data: here a synthetic signal; in your code, a sensor log (neurohex::read_series reads
  // a one-column text file).
  std::mt19937 rng(kNoiseSeed);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<double> input(kSteps), target(kSteps);
  for (std::size_t t = 0; t < kSteps; ++t) {
    const double x = static_cast<double>(t);
    input[t] = 0.6 * std::sin(2 * std::numbers::pi * x / 40) +
               0.3 * std::sin(2 * std::numbers::pi * x / 13) + noise(rng);
  }
  for (std::size_t t = 0; t < kSteps; ++t)
    target[t] = std::tanh(2 * input[t >= kDelay ? t - kDelay : 0]);

  // The whole protocol in one call: a fresh network trained online, frozen, scored.
  neurohex::reservoir::EsnParams params;  // defaults: 30 neurons, spectral radius 0.95, IP on
  std::optional<neurohex::reservoir::Esn> model;
  const auto r = neurohex::reservoir::evaluate_split(params, kNetworkSeed, input, target,
                                                     kTrainFraction, &model);
  std::printf("reservoir of %d neurons, %zu training steps: held-out NRMSE %.3f\n", model->size(),
              r.train_steps, r.nrmse);

  // The same network stepped by hand, as a controller would use it (frozen now).
  double last = 0.0;
  for (std::size_t t = kSteps - 10; t < kSteps; ++t) {
    model->step(input[t]);
    last = model->predict(0);
  }
  std::printf("last prediction %.3f for target %.3f\n", last, target[kSteps - 1]);
  return std::isfinite(r.nrmse) && r.nrmse < 1.0 ? 0 : 1;  // 1.0 = no better than the mean
}
