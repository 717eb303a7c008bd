#pragma once
/// @file series_io.hpp
/// Reading and writing time series stored as one number per line (the format of the AMOS-II
/// recordings in $NEUROHEX_DATA_DIR): LF or CRLF line endings, with or without a final newline.
#include <filesystem>
#include <string_view>
#include <vector>

namespace neurohex {

/// Parses a series from text. `source` names the file in error messages. Throws InputError for
/// an empty series, a non-numeric line (with its number), NaN or Inf.
std::vector<double> parse_series(std::string_view text, std::string_view source);

/// Reads a series from a file; throws InputError when it is missing or unreadable.
std::vector<double> read_series(const std::filesystem::path& path);

/// Writes a series, one value per line with full precision, atomically.
void write_series(const std::filesystem::path& path, const std::vector<double>& values);

/// Reads a whole file into a string; throws InputError when it is missing, unreadable, not a
/// regular file (a device or FIFO) or larger than 1 GiB.
std::string read_text_file(const std::filesystem::path& path);

}  // namespace neurohex
