#pragma once
/// @file png_writer.hpp
/// Snapshots: an RgbImage saved as an 8-bit RGB PNG file (libpng), written atomically.
#include <filesystem>
#include <string>

#include "neurohex/render/image.hpp"

namespace neurohex::render {

/// Encodes the image as PNG bytes. Throws InputError for an empty image or one whose pixel
/// buffer does not match width·height·3.
[[nodiscard]] std::string encode_png(const RgbImage& image);

/// Writes the image to path via a temporary sibling + rename (core/atomic_file.hpp), so a
/// reader never sees half a PNG. Throws InputError if the folder is not writable.
void write_png(const std::filesystem::path& path, const RgbImage& image);

}  // namespace neurohex::render
