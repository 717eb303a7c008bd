#pragma once
/// @file yaml_keys.hpp
/// Duplicate keys in YAML text (YAML forbids them; yaml-cpp keeps the first silently).
#include <string_view>

namespace neurohex {

/// Throws InputError "SOURCE:LINE:COL: duplicate key 'K' (first at line N)" when a mapping of
/// the first YAML document in `text` holds a key twice. `text` must already parse. parse_yaml()
/// (every config file) and the sweep spec reader call it.
void require_unique_keys(std::string_view text, std::string_view source);

}  // namespace neurohex
