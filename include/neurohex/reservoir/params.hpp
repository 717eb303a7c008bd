#pragma once
/// @file params.hpp
/// Every hyperparameter of the echo state network forward model (model.md §3), as plain data.
///
/// Defaults are the paper's values (Manoonpong et al., IJCNN 2014, Table I) unless marked
/// [choose] (measured here, see docs/reservoir.md) or [fix] (a defect of the reference code that
/// is not copied). Each struct lists its fields once in visit_fields(), so it loads from YAML
/// (core/config.hpp) and is saved inside every model file. validate() throws InputError naming
/// the key and its allowed range.
///
/// YAML example (every key optional):
/// @code
///   reservoir: {size: 30, spectral_radius: 0.95, leak: 0.9, leak_convention: paper_eq1}
///   ip: {rule: weibull, eta: 0.0005, schedule: warmup, warmup_steps: 800}
///   rls: {forgetting: 0.99, beta: 0.0001}
///   readout: {mode: gated}
/// @endcode
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "neurohex/core/fields.hpp"

namespace neurohex::reservoir {

/// How the leak rate λ enters the state update. Named so that nobody confuses the two.
enum class LeakConvention {
  /// "paper_eq1": x ← (1 − λ)·x + λ·f — λ weights the NEW activation, as Eq. 1 is written.
  PaperEq1,
  /// "reference_code": x ← λ·x + (1 − λ)·f — λ weights the OLD state, as the GoRobots code.
  ReferenceCode,
};
std::span<const std::pair<LeakConvention, std::string_view>> enum_names(LeakConvention);

/// Optional preprocessing of each input channel before it enters the reservoir.
enum class InputFilter {
  /// "none": the input is used as it is.
  None,
  /// "median3": the median of the last three samples; removes isolated one-sample glitches
  /// at the cost of one step of delay (the foot signal lags the CTr input by ≈ 2 steps anyway).
  Median3,
};
std::span<const std::pair<InputFilter, std::string_view>> enum_names(InputFilter);

/// The reservoir: size, sparse random weights, leaky tanh neurons (model.md §3.1, Eq. 1).
struct ReservoirParams {
  int size = 30;                  ///< N, number of neurons (Table I)
  double spectral_radius = 0.95;  ///< true spectral radius of W after scaling (Table I) [fix]
  double density = 0.5;           ///< fraction of non-zero entries of W (Table I)
  double input_density = 0.5;     ///< fraction of non-zero entries of W_in (Table I; [ref] 0.3)
  double input_scale = 0.1;       ///< W_in entries ~ U(−input_scale, input_scale) (Table I)
  double state_bias = 0.001;      ///< b_o, constant net-input bias of every neuron (Table I)
  double leak = 0.9;              ///< λ of Eq. 1 (Table I), read with leak_convention
  LeakConvention leak_convention = LeakConvention::PaperEq1;  ///< default: as Eq. 1 is written
  InputFilter input_filter =
      InputFilter::Median3;  ///< [choose] removes glitches, docs/reservoir.md

  /// Throws InputError naming `where`, the key and its range when a value is out of range.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(size, spectral_radius, density, input_density, input_scale, state_bias, leak,
                  leak_convention, input_filter)
};

/// Target distribution of intrinsic plasticity.
enum class IpRule {
  Off,      ///< "off": gain a = 1 and bias b = 0 stay fixed.
  Weibull,  ///< "weibull": Weibull(k, λ_W) target on y' = (1 + y)/2 (derived, docs/derivations.md)
  Gaussian,  ///< "gaussian": Gaussian(μ, σ) target on y (Schrauwen et al. 2008)
};
std::span<const std::pair<IpRule, std::string_view>> enum_names(IpRule);

/// When intrinsic plasticity adapts gain and bias.
enum class IpSchedule {
  Warmup,       ///< "warmup": only during the first warmup_steps online steps, then frozen;
                ///< the readout trains from the first step.
  WarmupFirst,  ///< "warmup_first": IP alone during the first warmup_steps online steps (the
                ///< readout is not trained yet), then IP is frozen and the readout trains.
  Always,       ///< "always": during every online step while learning is on.
};
std::span<const std::pair<IpSchedule, std::string_view>> enum_names(IpSchedule);

/// Intrinsic plasticity of every neuron's gain a and bias b in tanh(a·z + b) (model.md §3.2).
struct IpParams {
  IpRule rule =
      IpRule::Off;    ///< [choose] off: every IP setting measured made the real-data NRMSE worse
  double eta = 5e-4;  ///< η, learning rate [choose]
  IpSchedule schedule = IpSchedule::Warmup;  ///< [choose] measured, docs/reservoir.md
  long long warmup_steps = 800;              ///< steps of IP for the warmup schedule [choose]
  double weibull_shape = 2.0;                ///< k of the Weibull target [choose]
  double weibull_scale = 0.3;                ///< λ_W of the Weibull target [choose]
  double gaussian_mean = 0.0;                ///< μ of the Gaussian target (Schrauwen et al.)
  double gaussian_std = 0.2;                 ///< σ of the Gaussian target (Schrauwen et al.)
  double min_gain = 0.05;      ///< a is kept ≥ min_gain so η/a stays finite [choose]
  double max_gain = 10.0;      ///< a is kept ≤ max_gain [choose]
  double max_abs_bias = 10.0;  ///< |b| is kept ≤ max_abs_bias [choose]

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(rule, eta, schedule, warmup_steps, weibull_shape, weibull_scale, gaussian_mean,
                  gaussian_std, min_gain, max_gain, max_abs_bias)
};

/// How RLS forgets old data.
enum class ForgettingMode {
  /// "exponential": ρ ← (ρ − k·xᵀ·ρ)/λ, all directions forget at once (model.md §3.3); directions
  /// the input does not excite grow by 1/λ per step, held by the max_trace_ratio guard.
  Exponential,
  /// "directional": information is forgotten only along the direction x excites
  /// (Kulhavý 1987; Bittanti et al. 1990), ρ⁻¹ ← ρ⁻¹ + (1 − (1 − λ)/(xᵀρx))·x·xᵀ; directions
  /// that are not excited keep their ρ, so there is no wind-up at all.
  Directional,
};
std::span<const std::pair<ForgettingMode, std::string_view>> enum_names(ForgettingMode);

/// Recursive least squares with forgetting for the linear readout (model.md §3.3).
struct RlsParams {
  double forgetting = 0.99;                                      ///< λ_RLS (Table I)
  ForgettingMode forgetting_mode = ForgettingMode::Exponential;  ///< [choose] docs/reservoir.md
  double beta = 1e-4;  ///< ρ(0) = I/β (Table I; the [ref] code effectively used I)
  /// Anti-wind-up of exponential forgetting: eigenvalues of ρ above ρ_max = max_covariance_ratio/β
  /// are clipped to ρ_max (see rls_readout.hpp). [choose] docs/reservoir.md
  double max_covariance_ratio = 1e6;
  /// Regularised forgetting: the information matrix ρ⁻¹ gets regularization·β·I back at the
  /// rate it is forgotten, one coordinate per step (a rank-1 update), so it cannot decay below
  /// ≈ regularization·β·I in directions the input never excites. 0 = off. [choose]
  double regularization = 0.0;

  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(forgetting, forgetting_mode, beta, max_covariance_ratio, regularization)
};

/// How several outputs (one per gait) are trained and read (model.md §3.4).
enum class ReadoutMode {
  /// "gated": only the active gait's output is trained and used; the others stay frozen.
  Gated,
  /// "paper_sum": the active output is trained toward the target, all others toward 0, and
  /// the prediction is the sum of all outputs (the paper's protocol, as its code trains it).
  PaperSum,
};
std::span<const std::pair<ReadoutMode, std::string_view>> enum_names(ReadoutMode);

/// Readout options.
struct ReadoutParams {
  ReadoutMode mode = ReadoutMode::Gated;  ///< model.md §3.4 "do better"

  void validate(std::string_view) const {}

  NEUROHEX_FIELDS(mode)
};

/// Everything that defines an echo state network forward model.
struct EsnParams {
  ReservoirParams reservoir;
  IpParams ip;
  RlsParams rls;
  ReadoutParams readout;

  /// Validates every section; messages read "<where>.reservoir: leak = 2 is outside (0, 1]".
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(reservoir, ip, rls, readout)
};

/// Largest reservoir accepted (the spectral scaling is O(N³)).
inline constexpr int kMaxReservoirSize = 5000;

}  // namespace neurohex::reservoir
