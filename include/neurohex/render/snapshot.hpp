#pragma once
/// @file snapshot.hpp
/// The `--snapshot STEP:FILE.png` option: which control step to save as which PNG file.
#include <filesystem>
#include <string_view>

namespace neurohex::render {

/// One requested snapshot: after control step `step` (0 = the initial state), save `file`.
struct SnapshotRequest {
  long step = 0;
  std::filesystem::path file;
};

/// Parses "STEP:FILE.png" (e.g. "120:out/stairs.png"). Throws InputError naming the option
/// when STEP is not a non-negative integer, FILE is empty or does not end in ".png", or the
/// folder of FILE is not writable (checked now, before a long run).
[[nodiscard]] SnapshotRequest parse_snapshot_request(std::string_view text,
                                                     std::string_view option = "--snapshot");

}  // namespace neurohex::render
