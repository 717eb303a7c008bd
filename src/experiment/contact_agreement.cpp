#include "neurohex/experiment/contact_agreement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "neurohex/core/error.hpp"

namespace neurohex::experiment {

ContactAgreementMeter::ContactAgreementMeter(double threshold, long reserve_steps)
    : threshold_(threshold) {
  stance_.reserve(static_cast<std::size_t>(reserve_steps));
  contact_.reserve(static_cast<std::size_t>(reserve_steps));
}

void ContactAgreementMeter::add(const std::array<bool, kLegCount>& stance,
                                const std::array<double, kLegCount>& foot) {
  std::array<bool, kLegCount> loaded{};
  for (int i = 0; i < kLegCount; ++i) loaded[i] = foot[i] >= threshold_;
  stance_.push_back(stance);
  contact_.push_back(loaded);
}

ContactAgreement ContactAgreementMeter::result(int max_lag, long skip) const {
  ContactAgreement r;
  const long n = static_cast<long>(stance_.size());
  for (int lag = 0; lag <= max_lag; ++lag) {
    long agree = 0, total = 0;
    for (long t = skip; t + lag < n; ++t) {
      const auto& s = stance_[static_cast<std::size_t>(t)];
      const auto& c = contact_[static_cast<std::size_t>(t + lag)];
      for (int i = 0; i < kLegCount; ++i) agree += s[i] == c[i] ? 1 : 0;
      total += kLegCount;
    }
    r.fraction_by_lag.push_back(total > 0 ? static_cast<double>(agree) / static_cast<double>(total)
                                          : 0.0);
  }
  const auto best = std::max_element(r.fraction_by_lag.begin(), r.fraction_by_lag.end());
  r.best_lag_steps = static_cast<int>(best - r.fraction_by_lag.begin());
  r.best_fraction = *best;
  r.zero_lag_fraction = r.fraction_by_lag.front();
  return r;
}

}  // namespace neurohex::experiment

namespace neurohex::experiment {

ContactAgreementCheckpoint ContactAgreementMeter::checkpoint() const {
  return {threshold_, stance_, contact_};
}

void ContactAgreementMeter::check(const ContactAgreementCheckpoint& c) const {
  if (!std::isfinite(c.threshold)) {
    throw InputError(
        fmt::format("contact agreement checkpoint: threshold = {} is not finite", c.threshold));
  }
  if (c.stance.size() != c.contact.size()) {
    throw InputError(fmt::format("contact agreement checkpoint: {} stance rows but {} contact rows",
                                 c.stance.size(), c.contact.size()));
  }
}

void ContactAgreementMeter::restore(const ContactAgreementCheckpoint& c) {
  check(c);
  auto stance = c.stance;  // copies first: a failed allocation changes nothing
  auto contact = c.contact;
  threshold_ = c.threshold;
  stance_.swap(stance);
  contact_.swap(contact);
}

}  // namespace neurohex::experiment
