#pragma once
/// @file image.hpp
/// An 8-bit RGB image in memory: what the renderer produces and the PNG / video writers consume.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace neurohex::render {

/// Bytes per pixel of an RGB image (red, green, blue; no alpha).
inline constexpr int kRgbChannels = 3;

/// A row-major RGB image, top row first (the way image files and video frames store it).
struct RgbImage {
  int width = 0;   ///< Pixels per row.
  int height = 0;  ///< Number of rows.
  /// width·height·3 bytes: pixel (x, y) starts at byte 3·(y·width + x), y = 0 is the top row.
  std::vector<std::uint8_t> pixels;

  /// Resizes to width × height (contents unspecified; no allocation if the size is unchanged).
  void resize(int w, int h) {
    width = w;
    height = h;
    pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * kRgbChannels);
  }
  /// The first of the three bytes of pixel (x, y); no bounds check.
  [[nodiscard]] const std::uint8_t* at(int x, int y) const {
    return pixels.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                            static_cast<std::size_t>(x)) *
                               kRgbChannels;
  }
};

}  // namespace neurohex::render
