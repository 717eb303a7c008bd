#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "neurohex/core/error.hpp"
#include "neurohex/render/renderer.hpp"
#include "test_scene.hpp"

namespace neurohex::render {
namespace {

using testing::Scene;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kCentreSide = 20;

CameraParams fixed_at_origin() {
  CameraParams camera;
  camera.mode = CameraMode::Fixed;
  camera.lookat = {0.0, 0.0, 0.1};
  camera.distance_m = 2.0;
  camera.elevation_deg = -20.0;
  return camera;
}

double mean_brightness_of_row(const RgbImage& image, int y) {
  double sum = 0.0;
  for (int x = 0; x < image.width; ++x) {
    const auto* p = image.at(x, y);
    sum += p[0] + p[1] + p[2];
  }
  return sum / (3.0 * image.width);
}

TEST(Renderer, ImageHasRequestedSizeAndIsNotUniform) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  const RgbImage image = renderer.render(scene.model, scene.data, fixed_at_origin());
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  ASSERT_EQ(image.pixels.size(), static_cast<std::size_t>(kWidth * kHeight * 3));
  std::set<std::tuple<int, int, int>> colours;
  for (int y = 0; y < kHeight; y += 4) {
    for (int x = 0; x < kWidth; x += 4) {
      const auto* p = image.at(x, y);
      colours.emplace(p[0], p[1], p[2]);
    }
  }
  EXPECT_GT(colours.size(), 10u) << "the image is (nearly) uniform";
  EXPECT_FALSE(renderer.gl_renderer().empty());
}

TEST(Renderer, BoxColourAppearsNearTheCentre) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  const RgbImage image = renderer.render(scene.model, scene.data, fixed_at_origin());
  EXPECT_GT(testing::red_fraction_near_centre(image, kCentreSide), 0.9);
  // ... and not in the image corners (floor or background there).
  EXPECT_FALSE(testing::is_red(image, 2, 2));
  EXPECT_FALSE(testing::is_red(image, kWidth - 3, kHeight - 3));
}

TEST(Renderer, RowsAreTopDown) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  CameraParams camera = fixed_at_origin();
  camera.elevation_deg = -5.0;  // the horizon (black background) in the upper part
  camera.distance_m = 3.0;
  const RgbImage image = renderer.render(scene.model, scene.data, camera);
  EXPECT_LT(mean_brightness_of_row(image, 0) + 20.0, mean_brightness_of_row(image, kHeight - 1))
      << "the top row should show the background, the bottom row the lit floor";
}

TEST(Renderer, SameSceneRendersIdenticallyTwice) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  const RgbImage first = renderer.render(scene.model, scene.data, fixed_at_origin());
  RgbImage second;
  renderer.render_into(scene.model, scene.data, fixed_at_origin(), second);
  EXPECT_EQ(first.pixels, second.pixels);
  Renderer other(scene.model, kWidth, kHeight);
  EXPECT_EQ(first.pixels, other.render(scene.model, scene.data, fixed_at_origin()).pixels)
      << "a second renderer (own GL context) differs";
}

TEST(Renderer, TrackingCameraFollowsTheBody) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  scene.move_box(2.0, 1.0);
  CameraParams tracking;
  tracking.mode = CameraMode::Tracking;
  tracking.track_body = scene.box_body;
  tracking.distance_m = 2.0;
  const RgbImage followed = renderer.render(scene.model, scene.data, tracking);
  EXPECT_GT(testing::red_fraction_near_centre(followed, kCentreSide), 0.9);
  const RgbImage fixed = renderer.render(scene.model, scene.data, fixed_at_origin());
  EXPECT_LT(testing::red_fraction_near_centre(fixed, kCentreSide), 0.1)
      << "the fixed camera still looks at the origin, where the box no longer is";
}

TEST(Renderer, LookatOffsetShiftsTheView) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  CameraParams camera;
  camera.track_body = scene.box_body;
  camera.distance_m = 2.0;
  camera.lookat_offset = {0.0, 0.0, 1.0};  // look 1 m above the box
  const RgbImage image = renderer.render(scene.model, scene.data, camera);
  EXPECT_LT(testing::red_fraction_near_centre(image, kCentreSide), 0.1);
}

TEST(CameraPreset, NamedViewsDifferAndUnknownNamesAreRefused) {
  const CameraParams three_quarter = camera_preset("three_quarter", "--view");
  EXPECT_EQ(three_quarter.azimuth_deg, CameraParams{}.azimuth_deg) << "the default view";
  const CameraParams side = camera_preset("side", "--view");
  EXPECT_EQ(side.azimuth_deg, 90.0) << "looks along +y, from the robot's right";
  EXPECT_LT(camera_preset("top", "--view").elevation_deg, -80.0);
  for (const char* name : {"three_quarter", "side", "front", "top"}) {
    EXPECT_NO_THROW(camera_preset(name, "--view").validate("test")) << name;
  }
  try {
    camera_preset("diagonal", "--view");
    FAIL() << "an unknown view must be refused";
  } catch (const neurohex::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--view diagonal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("side"), std::string::npos) << "lists the valid names";
  }
}

TEST(CameraPreset, SideViewShowsTheBoxAtTheCentre) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  Renderer renderer(scene.model, kWidth, kHeight);
  CameraParams camera = camera_preset("side", "--view");
  camera.track_body = scene.box_body;
  const RgbImage image = renderer.render(scene.model, scene.data, camera);
  EXPECT_GT(testing::red_fraction_near_centre(image, kCentreSide), 0.9);
}

TEST(Renderer, ImageLargerThanTheModelsOffscreenBufferWorks) {
  NEUROHEX_REQUIRE_EGL();
  Scene scene;
  ASSERT_LT(scene.model->vis.global.offwidth, 800) << "the test needs the default 640x480";
  Renderer renderer(scene.model, 800, 600);
  const RgbImage image = renderer.render(scene.model, scene.data, fixed_at_origin());
  EXPECT_EQ(image.width, 800);
  EXPECT_GT(testing::red_fraction_near_centre(image, kCentreSide), 0.9);
  EXPECT_EQ(scene.model->vis.global.offwidth, 640) << "the caller's model was modified";
}

TEST(Renderer, RejectsBadSizesAndCameras) {
  Scene scene;
  EXPECT_THROW(Renderer(scene.model, 0, 10), InputError);
  EXPECT_THROW(Renderer(scene.model, 10, kMaxImageSide + 1), InputError);
  RenderParams params;
  params.samples = 99;
  EXPECT_THROW(Renderer(scene.model, 10, 10, params), InputError);
  params = {};
  params.shadow_size = 10;
  EXPECT_THROW(Renderer(scene.model, 10, 10, params), InputError);
  CameraParams camera;
  camera.distance_m = 0.0;
  EXPECT_THROW(camera.validate("camera"), InputError);
  camera = {};
  camera.elevation_deg = 120.0;
  EXPECT_THROW(camera.validate("camera"), InputError);
  NEUROHEX_REQUIRE_EGL();
  Renderer renderer(scene.model, 32, 32);
  CameraParams unknown_body;
  unknown_body.track_body = scene.model->nbody;
  EXPECT_THROW(std::ignore = renderer.render(scene.model, scene.data, unknown_body), InputError);
}

}  // namespace
}  // namespace neurohex::render

namespace neurohex::render {
namespace {

/// A flat height field seen from above; its heights can be changed after loading.
constexpr const char* kHeightFieldXml = R"(
<mujoco>
  <asset><hfield name="terrain" nrow="16" ncol="16" size="2 2 0.5 0.05"/></asset>
  <worldbody>
    <light pos="1 -1 3" dir="-0.3 0.3 -1" castshadow="false"/>
    <geom type="hfield" hfield="terrain" rgba="0.3 0.7 0.3 1"/>
  </worldbody>
</mujoco>
)";

TEST(Renderer, UploadedHeightFieldChangesThePicture) {
  NEUROHEX_REQUIRE_EGL();
  const auto path = std::filesystem::temp_directory_path() /
                    ("neurohex_render_hfield_" + std::to_string(::getpid()) + ".xml");
  std::ofstream(path) << kHeightFieldXml;
  char error[1000] = "";
  mjModel* model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  std::filesystem::remove(path);
  ASSERT_NE(model, nullptr) << error;
  mjData* data = mj_makeData(model);
  mj_forward(model, data);
  CameraParams camera;
  camera.mode = CameraMode::Fixed;
  camera.distance_m = 4.0;
  camera.elevation_deg = -35.0;
  Renderer renderer(model, 160, 120);
  const RgbImage flat = renderer.render(model, data, camera);
  for (int i = 0; i < model->hfield_nrow[0] * model->hfield_ncol[0]; ++i) {
    model->hfield_data[i] = static_cast<float>((i * 7) % 5) / 4.0f;  // a bumpy relief
  }
  EXPECT_EQ(renderer.render(model, data, camera).pixels, flat.pixels)
      << "without an upload the GPU copy should still be flat";
  renderer.upload_height_fields(model);
  EXPECT_NE(renderer.render(model, data, camera).pixels, flat.pixels);
  mj_deleteData(data);
  mj_deleteModel(model);
}

}  // namespace
}  // namespace neurohex::render
