#pragma once
/// @file input_error.hpp
/// The message of the InputError a call throws: what the bad-input unit tests compare.
#include <string>
#include <string_view>

#include "neurohex/core/error.hpp"

namespace neurohex::test {

/// The what() of the InputError that `call()` throws, or `none` when it throws nothing (any
/// other exception propagates and fails the test).
template <class Call>
std::string input_error_of(Call&& call, std::string_view none = "") {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return std::string(none);
}

}  // namespace neurohex::test
