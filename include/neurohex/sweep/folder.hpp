#pragma once
/// @file folder.hpp
/// What a sweep folder belongs to. `S/sweep.json` records the grid a folder was made for (a
/// fingerprint of every point id of the whole grid, all shards), so a second sweep with another
/// spec into the same folder is refused instead of mixing its rows with the old grid's.
#include <filesystem>
#include <string>
#include <vector>

#include "neurohex/sweep/spec.hpp"

namespace neurohex::sweep {

/// The name of the record inside a sweep folder.
inline constexpr const char* kSweepRecord = "sweep.json";

/// A fingerprint of the whole grid (every point's id, in order).
std::string grid_fingerprint(const std::vector<RunPoint>& grid);

/// Makes `out/runs/`, then writes `out/sweep.json` for `grid`, or checks that the one there is
/// for the same grid. Throws InputError naming the folder when a file is in the way of
/// `out/runs`, when the folder holds another grid, or when its record does not parse.
void claim_sweep_folder(const std::filesystem::path& out, const std::vector<RunPoint>& grid,
                        const std::string& spec_file);

/// The fingerprint recorded in `dir/sweep.json`, or "" when the folder has none (made before
/// the record existed). Throws InputError when the record does not parse.
std::string recorded_fingerprint(const std::filesystem::path& dir);

}  // namespace neurohex::sweep
