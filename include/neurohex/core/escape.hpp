#pragma once
/// @file escape.hpp
/// A library's message made safe for a terminal or a JSON log (error.hpp's printable() is the
/// same, cut to kMaxQuotedChars for a quote of a user's file).
#include <cstddef>
#include <string>
#include <string_view>

namespace neurohex {

/// `text` with every byte outside printable ASCII (control bytes, DEL, bytes ≥ 0x80) as \xNN.
/// nlohmann-json quotes the byte it stopped at ("last read: '…'") raw, so a UTF-16 or binary
/// file would otherwise put raw bytes into an error message. With `max_chars`, the escaped text
/// is cut once it has that many characters and ends in "…".
inline std::string escaped(std::string_view text, std::size_t max_chars = std::string_view::npos) {
  constexpr unsigned char kFirstPrintable = 0x20;
  constexpr unsigned char kDelete = 0x7f;
  constexpr std::string_view kHex = "0123456789abcdef";
  constexpr unsigned kNibbleBits = 4;
  constexpr unsigned kNibbleMask = 0xf;
  std::string out;
  for (const char c : text) {
    if (out.size() >= max_chars) return out + "…";
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= kFirstPrintable && byte < kDelete) {
      out += c;
    } else {
      out += "\\x";
      out += kHex[byte >> kNibbleBits];
      out += kHex[byte & kNibbleMask];
    }
  }
  return out;
}

}  // namespace neurohex
