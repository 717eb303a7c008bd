#pragma once
/// @file atomic_file.hpp
/// Crash-safe output: a file is written to a temporary sibling, flushed to disk, then renamed
/// over the destination, so a reader sees either the old file or the complete new one.
/// The temporary sibling of `dir/name` is `dir/.name.tmp.<pid>`: a process killed while
/// writing leaves at most that file, which no reader opens (readers open `name` only). The next
/// successful write of the same name removes such leftovers of writers that are no longer
/// alive (a live writer's temporary file is never touched).
#include <filesystem>
#include <string_view>

namespace neurohex {

/// Writes content to path atomically (temporary sibling, fsync, rename), then removes stale
/// temporary siblings of dead writers. Throws InputError when the folder is not writable or
/// the data cannot be flushed to disk (the destination is then left as it was).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Throws InputError unless a file can be created at path (checked before long runs start).
void require_writable(const std::filesystem::path& path);

}  // namespace neurohex
