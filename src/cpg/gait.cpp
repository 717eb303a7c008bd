#include "neurohex/cpg/gait.hpp"

#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"

namespace neurohex::cpg {

namespace {

constexpr std::array<std::pair<Gait, std::string_view>, 4> kGaitNames = {{
    {Gait::Wave, "wave"},
    {Gait::Tetrapod, "tetrapod"},
    {Gait::Caterpillar, "caterpillar"},
    {Gait::Tripod, "tripod"},
}};

/// model.md §2.2 presets.
constexpr std::array<double, 4> kGaitMi = {0.04, 0.06, 0.09, 0.18};

}  // namespace

std::span<const std::pair<Gait, std::string_view>> enum_names(Gait) {
  return kGaitNames;
}

std::string_view gait_name(Gait gait) {
  return kGaitNames[static_cast<std::size_t>(gait)].second;
}

double gait_mi(Gait gait) {
  return kGaitMi[static_cast<std::size_t>(gait)];
}

std::string gait_name_list() {
  std::string list;
  for (const auto& [gait, name] : kGaitNames) {
    if (!list.empty()) list += ", ";
    list += name;
  }
  return list;
}

Gait parse_gait(std::string_view name) {
  for (const auto& [gait, text] : kGaitNames) {
    if (text == name) return gait;
  }
  throw InputError("unknown gait '" + std::string(name) + "'; valid: " + gait_name_list());
}

void require_valid_mi(std::string_view where, std::string_view key, double mi) {
  require_in(where, key, mi, kMinMi, kMaxMi);
}

}  // namespace neurohex::cpg
