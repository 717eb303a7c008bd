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

/// What a write to `path` replaces: `path` itself when nothing is there or it is a regular
/// file; the regular file a symbolic link points to (resolved, so the link stays a link and
/// the file it names is replaced atomically in its own folder). Throws InputError for anything
/// else at `path`: a folder, a device node (`/dev/null`), a FIFO, a socket, a link to one of
/// those or a dangling link; these are never replaced or written through.
std::filesystem::path write_destination(const std::filesystem::path& path);

/// Writes content to write_destination(path) atomically (temporary sibling, fsync, rename), then
/// removes stale temporary siblings of dead writers. Throws InputError when the folder is not
/// writable or the data cannot be flushed to disk (the destination is then left as it was).
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Throws InputError unless a file can be created at path (checked before long runs start):
/// write_destination(path) must accept it and its folder must exist and be writable.
void require_writable(const std::filesystem::path& path);

}  // namespace neurohex
