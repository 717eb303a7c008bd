#include "neurohex/render/png_writer.hpp"

#include <fmt/format.h>
#include <png.h>

#include <csetjmp>
#include <stdexcept>
#include <vector>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::render {

namespace {

constexpr int kBitDepth = 8;

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), size);
}
void flush_nothing(png_structp) {}

/// The libpng calls; returns false if libpng reported an error (it longjmps back here).
/// Kept free of C++ objects with destructors, as setjmp/longjmp require.
bool write_with_libpng(png_structp png, png_infop info, const RgbImage& image, png_bytepp rows,
                       std::string* out) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_set_write_fn(png, out, append_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), kBitDepth, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

void check_image(const RgbImage& image) {
  const auto expected =
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * kRgbChannels;
  if (image.width <= 0 || image.height <= 0 || image.pixels.size() != expected) {
    throw InputError(fmt::format("png: image {}x{} has {} bytes, expected width·height·3 = {}",
                                 image.width, image.height, image.pixels.size(), expected));
  }
}

}  // namespace

std::string encode_png(const RgbImage& image) {
  check_image(image);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  const std::size_t stride = static_cast<std::size_t>(image.width) * kRgbChannels;
  for (std::size_t y = 0; y < rows.size(); ++y) {
    // libpng's API takes non-const rows but only reads them when writing.
    rows[y] = const_cast<png_bytep>(image.pixels.data() + y * stride);
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("png: libpng could not allocate its structures");
  }
  std::string out;
  const bool ok = write_with_libpng(png, info, image, rows.data(), &out);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("png: libpng failed to encode the image");
  return out;
}

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  write_file_atomically(path, encode_png(image));
}

}  // namespace neurohex::render
