#pragma once
/// @file gait.hpp
/// Gait presets (model.md §2.2): a gait is only a value of MI; the pattern emerges from the fixed
/// delay lines read against the period MI sets. Any MI in [kMinMi, kMaxMi] is allowed.
///
///     wave 0.04 · tetrapod 0.06 · caterpillar 0.09 · tripod 0.18
#include <array>
#include <span>
#include <string>
#include <string_view>
#include <utility>

namespace neurohex::cpg {

enum class Gait { Wave, Tetrapod, Caterpillar, Tripod };

inline constexpr double kMinMi = 0.0;  ///< smallest MI accepted
inline constexpr double kMaxMi = 0.5;  ///< largest MI accepted

/// Names for config files and the CLI ("wave", "tetrapod", "caterpillar", "tripod").
std::span<const std::pair<Gait, std::string_view>> enum_names(Gait);
std::string_view gait_name(Gait gait);
/// MI of a preset (model.md §2.2).
double gait_mi(Gait gait);
/// Parses a gait name; throws InputError listing the valid names.
Gait parse_gait(std::string_view name);
/// "wave, tetrapod, caterpillar, tripod".
std::string gait_name_list();
/// Throws InputError naming `where`/`key` unless kMinMi ≤ mi ≤ kMaxMi.
void require_valid_mi(std::string_view where, std::string_view key, double mi);

}  // namespace neurohex::cpg
