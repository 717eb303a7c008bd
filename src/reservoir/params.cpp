#include "neurohex/reservoir/params.hpp"

#include <limits>
#include <string>

#include "neurohex/core/validate.hpp"

namespace neurohex::reservoir {

namespace {
constexpr std::array<std::pair<LeakConvention, std::string_view>, 2> kLeakNames = {
    {{LeakConvention::PaperEq1, "paper_eq1"}, {LeakConvention::ReferenceCode, "reference_code"}}};
constexpr std::array<std::pair<InputFilter, std::string_view>, 2> kFilterNames = {
    {{InputFilter::None, "none"}, {InputFilter::Median3, "median3"}}};
constexpr std::array<std::pair<IpRule, std::string_view>, 3> kIpNames = {
    {{IpRule::Off, "off"}, {IpRule::Weibull, "weibull"}, {IpRule::Gaussian, "gaussian"}}};
constexpr std::array<std::pair<IpSchedule, std::string_view>, 3> kScheduleNames = {
    {{IpSchedule::Warmup, "warmup"},
     {IpSchedule::WarmupFirst, "warmup_first"},
     {IpSchedule::Always, "always"}}};
constexpr std::array<std::pair<ReadoutMode, std::string_view>, 2> kModeNames = {
    {{ReadoutMode::Gated, "gated"}, {ReadoutMode::PaperSum, "paper_sum"}}};

constexpr std::array<std::pair<ForgettingMode, std::string_view>, 2> kForgettingNames = {
    {{ForgettingMode::Exponential, "exponential"}, {ForgettingMode::Directional, "directional"}}};

constexpr double kHuge = std::numeric_limits<double>::max();

std::string section(std::string_view where, std::string_view name) {
  return std::string(where) + "." + std::string(name);
}
}  // namespace

std::span<const std::pair<LeakConvention, std::string_view>> enum_names(LeakConvention) {
  return kLeakNames;
}
std::span<const std::pair<InputFilter, std::string_view>> enum_names(InputFilter) {
  return kFilterNames;
}
std::span<const std::pair<IpRule, std::string_view>> enum_names(IpRule) {
  return kIpNames;
}
std::span<const std::pair<IpSchedule, std::string_view>> enum_names(IpSchedule) {
  return kScheduleNames;
}
std::span<const std::pair<ForgettingMode, std::string_view>> enum_names(ForgettingMode) {
  return kForgettingNames;
}
std::span<const std::pair<ReadoutMode, std::string_view>> enum_names(ReadoutMode) {
  return kModeNames;
}

void ReservoirParams::validate(std::string_view where) const {
  require_in(where, "size", size, 1, kMaxReservoirSize, Bounds::Closed);
  require_positive(where, "spectral_radius", spectral_radius);
  require_in(where, "density", density, 0.0, 1.0, Bounds::OpenLow);
  require_in(where, "input_density", input_density, 0.0, 1.0, Bounds::OpenLow);
  require_in(where, "input_scale", input_scale, 0.0, kHuge, Bounds::Closed);
  require_in(where, "state_bias", state_bias, -kHuge, kHuge, Bounds::Closed);
  require_in(where, "leak", leak, 0.0, 1.0, Bounds::OpenLow);
}

void IpParams::validate(std::string_view where) const {
  require_in(where, "eta", eta, 0.0, 1.0, Bounds::Closed);
  require_at_least(where, "warmup_steps", warmup_steps, 0);
  require_positive(where, "weibull_shape", weibull_shape);
  require_in(where, "weibull_scale", weibull_scale, 0.0, 1.0, Bounds::OpenLow);
  require_in(where, "gaussian_mean", gaussian_mean, -1.0, 1.0, Bounds::Open);
  require_positive(where, "gaussian_std", gaussian_std);
  require_positive(where, "min_gain", min_gain);
  require_in(where, "max_gain", max_gain, min_gain, kHuge, Bounds::OpenLow);
  require_positive(where, "max_abs_bias", max_abs_bias);
}

void RlsParams::validate(std::string_view where) const {
  // Below 0.5 the covariance more than doubles per step in every direction the input does
  // not excite; at 1e-300 the first step overflows it (found by the config probe).
  constexpr double kMinForgetting = 0.5;
  require_in(where, "forgetting", forgetting, kMinForgetting, 1.0);
  require_positive(where, "beta", beta);
  require_in(where, "max_covariance_ratio", max_covariance_ratio, 1.0, kHuge, Bounds::Closed);
  require_in(where, "regularization", regularization, 0.0, kHuge, Bounds::Closed);
}

void EsnParams::validate(std::string_view where) const {
  reservoir.validate(section(where, "reservoir"));
  ip.validate(section(where, "ip"));
  rls.validate(section(where, "rls"));
  readout.validate(section(where, "readout"));
}

}  // namespace neurohex::reservoir
