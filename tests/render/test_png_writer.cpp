#include <gtest/gtest.h>
#include <png.h>

#include <array>
#include <fstream>
#include <iterator>
#include <string>

#include "neurohex/core/error.hpp"
#include "neurohex/render/png_writer.hpp"
#include "temp_dir.hpp"
#include "test_scene.hpp"

namespace neurohex::render {
namespace {

constexpr std::array<unsigned char, 8> kPngSignature{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

/// A gradient with a different value in every channel, so a swapped channel or row shows.
RgbImage gradient(int width, int height) {
  RgbImage image;
  image.resize(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      auto* p = image.pixels.data() + 3 * (y * width + x);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 11);
      p[2] = static_cast<std::uint8_t>(x + y);
    }
  }
  return image;
}

std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t big_endian_u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
  return v;
}

/// Decodes PNG bytes with libpng's simplified API into RGB.
RgbImage decode(const std::string& bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  EXPECT_TRUE(png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()));
  png.format = PNG_FORMAT_RGB;
  RgbImage image;
  image.resize(static_cast<int>(png.width), static_cast<int>(png.height));
  EXPECT_TRUE(png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr));
  png_image_free(&png);
  return image;
}

TEST(PngWriter, WritesAValidPngWithTheImagesSize) {
  testing::TempDir dir("png");
  const auto path = dir.path() / "snap.png";
  write_png(path, gradient(37, 21));
  const std::string bytes = read_bytes(path);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_TRUE(
      std::equal(kPngSignature.begin(), kPngSignature.end(), bytes.begin(),
                 [](unsigned char a, char b) { return a == static_cast<unsigned char>(b); }));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian_u32(bytes, 16), 37u);
  EXPECT_EQ(big_endian_u32(bytes, 20), 21u);
  EXPECT_EQ(dir.entries(), 1) << "a temporary file was left behind";
}

TEST(PngWriter, PixelsRoundTripThroughLibpng) {
  const RgbImage image = gradient(64, 40);
  const RgbImage back = decode(encode_png(image));
  EXPECT_EQ(back.width, image.width);
  EXPECT_EQ(back.height, image.height);
  EXPECT_EQ(back.pixels, image.pixels);
}

TEST(PngWriter, RejectsInconsistentImagesAndUnwritableFolders) {
  RgbImage bad = gradient(4, 4);
  bad.pixels.pop_back();
  EXPECT_THROW(std::ignore = encode_png(bad), InputError);
  EXPECT_THROW(std::ignore = encode_png(RgbImage{}), InputError);
  EXPECT_THROW(write_png("/nonexistent_folder_neurohex/x.png", gradient(2, 2)), InputError);
}

TEST(PngWriter, SnapshotOfARenderedScene) {
  NEUROHEX_REQUIRE_EGL();
  testing::Scene scene;
  Renderer renderer(scene.model, 320, 240);
  CameraParams camera;
  camera.track_body = scene.box_body;
  camera.distance_m = 1.5;
  const RgbImage frame = renderer.render(scene.model, scene.data, camera);
  testing::TempDir dir("png_scene");
  const auto path = dir.path() / "scene.png";
  write_png(path, frame);
  EXPECT_EQ(decode(read_bytes(path)).pixels, frame.pixels);
}

}  // namespace
}  // namespace neurohex::render
