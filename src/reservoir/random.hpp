#pragma once
/// @file random.hpp
/// Portable seeded draws (std::uniform_real_distribution differs between standard libraries;
/// these do not): same seed → bit-identical reservoirs everywhere.
#include <Eigen/Core>

#include <cstdint>
#include <random>

namespace neurohex::reservoir::detail {

/// Uniform in [0, 1) from the top 53 bits of one 64-bit draw.
inline double uniform01(std::mt19937_64& rng) {
  constexpr double kScale = 1.0 / 9007199254740992.0;  // 2^-53
  return static_cast<double>(rng() >> 11) * kScale;
}

/// A rows×cols matrix whose entries are non-zero with probability `density`, drawn
/// U(−scale, scale).
inline Eigen::MatrixXd sparse_uniform(std::mt19937_64& rng, int rows, int cols, double density,
                                      double scale) {
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(rows, cols);
  for (int c = 0; c < cols; ++c) {
    for (int r = 0; r < rows; ++r) {
      const bool keep = uniform01(rng) < density;
      const double value = scale * (2.0 * uniform01(rng) - 1.0);
      if (keep) m(r, c) = value;
    }
  }
  return m;
}

}  // namespace neurohex::reservoir::detail
