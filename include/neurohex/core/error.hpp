#pragma once
/// @file error.hpp
/// The project's error types and the CLI exit codes they map to (docs/cli.md):
///   0 success, 1 a failed experiment or a numerical blow-up, 2 bad input.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

#include "neurohex/core/escape.hpp"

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

/// The longest piece of a user's file quoted in a message; the rest is cut off with "…".
inline constexpr std::size_t kMaxQuotedChars = 60;

/// `text` fit to quote in a message: every byte outside printable ASCII becomes \xNN and the
/// text is cut after kMaxQuotedChars characters, so binary garbage never reaches the terminal.
inline std::string printable(std::string_view text) {
  return escaped(text, kMaxQuotedChars);
}

/// A library exception's text without its leading "[tag] " (nlohmann-json's
/// "[json.exception.parse_error.101] "): what is left says where and why the parse stopped.
inline std::string_view untagged(std::string_view what) {
  constexpr std::string_view kTagEnd = "] ";
  if (what.empty() || what.front() != '[') return what;
  const auto end = what.find(kTagEnd);
  return end == std::string_view::npos ? what : what.substr(end + kTagEnd.size());
}

}  // namespace neurohex
