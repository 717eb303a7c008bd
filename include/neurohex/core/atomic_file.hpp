#pragma once
/// @file atomic_file.hpp
/// Crash-safe output: a file is written to a temporary sibling, flushed to disk, then renamed
/// over the destination, so a reader sees either the old file or the complete new one.
#include <filesystem>
#include <string_view>

namespace neurohex {

/// Writes content to path atomically. Throws InputError when the folder is not writable.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

/// Throws InputError unless a file can be created at path (checked before long runs start).
void require_writable(const std::filesystem::path& path);

}  // namespace neurohex
