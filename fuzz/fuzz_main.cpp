/// @file fuzz_main.cpp
/// The libFuzzer entry of every target; fuzz/CMakeLists.txt compiles it once per target with
/// NEUROHEX_FUZZ_ENTRY set to one function of entry_points.hpp. InputError is the expected
/// answer to bad input; anything else escapes and libFuzzer reports it as a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "entry_points.hpp"
#include "neurohex/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    neurohex::fuzz::NEUROHEX_FUZZ_ENTRY(text);
  } catch (const neurohex::InputError&) {
    // bad input, rejected with a message: the expected outcome
  }
  return 0;
}
