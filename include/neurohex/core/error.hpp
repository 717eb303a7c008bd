#pragma once
/// @file error.hpp
/// The project's error types and the CLI exit codes they map to (docs/cli.md):
///   0 success, 1 a failed experiment or a numerical blow-up, 2 bad input.
#include <stdexcept>
#include <string>

namespace neurohex {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitBadInput = 2;

/// Bad input from a user: a file, a key, a parameter. The message names the file, line or key
/// and the allowed range. The CLI exits with kExitBadInput.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A numerical blow-up (NaN, Inf, a diverging filter, an unstable simulation), detected where
/// it happened and never propagated. The CLI exits with kExitFailed.
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace neurohex
