#include "neurohex/sim/start.hpp"

#include <random>

#include "neurohex/core/validate.hpp"

namespace neurohex::sim {

namespace {
constexpr double kMaxDistanceM = 5.0;
constexpr double kMaxLateralM = 0.3;
constexpr double kMaxHeadingDeg = 90.0;
constexpr double kMaxSettleS = 10.0;
constexpr std::uint64_t kStartStream = 1;
}  // namespace

void StartParams::validate(std::string_view where) const {
  require_in(where, "distance_min_m", distance_min_m, 0.0, kMaxDistanceM);
  require_in(where, "distance_max_m", distance_max_m, distance_min_m, kMaxDistanceM);
  require_in(where, "lateral_max_m", lateral_max_m, 0.0, kMaxLateralM);
  require_in(where, "heading_max_deg", heading_max_deg, 0.0, kMaxHeadingDeg);
  require_in(where, "settle_s", settle_s, 0.0, kMaxSettleS);
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  // SplitMix64 (Steele, Lea, Flood 2014) of the combined value.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

StartPose draw_start(const StartParams& p, std::uint64_t seed, double front_offset_m) {
  std::mt19937_64 rng(derive_seed(seed, kStartStream));
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  StartPose s;
  s.distance_m = p.distance_max_m > p.distance_min_m ? uniform(p.distance_min_m, p.distance_max_m)
                                                     : p.distance_min_m;
  s.y_m = p.lateral_max_m > 0 ? uniform(-p.lateral_max_m, p.lateral_max_m) : 0.0;
  s.heading_deg = p.heading_max_deg > 0 ? uniform(-p.heading_max_deg, p.heading_max_deg) : 0.0;
  s.x_m = -s.distance_m - front_offset_m;
  return s;
}

}  // namespace neurohex::sim
