#pragma once
/// A tiny MuJoCo scene for the render tests: a grey floor, a light, and a red box on a free
/// joint at the origin (so tests can move it).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>

#include "neurohex/render/image.hpp"
#include "neurohex/render/renderer.hpp"

namespace neurohex::render::testing {

inline constexpr const char* kSceneXml = R"(
<mujoco model="render_test">
  <option timestep="0.002"/>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" castshadow="false" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" size="5 5 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="box" pos="0 0 0.1">
      <freejoint/>
      <geom name="box" type="box" size="0.1 0.1 0.1" rgba="0.9 0.1 0.1 1" mass="1"/>
    </body>
  </worldbody>
</mujoco>
)";

/// Owns the model and data of kSceneXml (loaded from a temporary file).
class Scene {
 public:
  Scene() {
    const auto path = std::filesystem::temp_directory_path() /
                      ("neurohex_render_scene_" + std::to_string(::getpid()) + ".xml");
    std::ofstream(path) << kSceneXml;
    char error[1000] = "";
    model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    std::filesystem::remove(path);
    if (model == nullptr) throw std::runtime_error(std::string("test scene: ") + error);
    data = mj_makeData(model);
    mj_forward(model, data);
    box_body = mj_name2id(model, mjOBJ_BODY, "box");
  }
  ~Scene() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;

  /// Moves the box to (x, y) on the floor and recomputes positions.
  void move_box(double x, double y) {
    data->qpos[0] = x;
    data->qpos[1] = y;
    mj_forward(model, data);
  }

  mjModel* model = nullptr;
  mjData* data = nullptr;
  int box_body = -1;
};

/// True when the pixel is clearly the box's red (shaded, so compared channel to channel).
inline bool is_red(const RgbImage& image, int x, int y) {
  const auto* p = image.at(x, y);
  return p[0] > 2 * p[1] && p[0] > 2 * p[2] && p[0] > 60;
}

/// Fraction of red pixels in the central square of side `side` pixels.
inline double red_fraction_near_centre(const RgbImage& image, int side) {
  int red = 0;
  for (int y = (image.height - side) / 2; y < (image.height + side) / 2; ++y) {
    for (int x = (image.width - side) / 2; x < (image.width + side) / 2; ++x) {
      red += is_red(image, x, y) ? 1 : 0;
    }
  }
  return static_cast<double>(red) / (side * side);
}

/// Skips the current test (visibly) when this machine cannot create an EGL context.
#define NEUROHEX_REQUIRE_EGL()                                                               \
  do {                                                                                       \
    if (!::neurohex::render::egl_available()) {                                              \
      GTEST_SKIP() << "EGL surfaceless rendering is not available here (install Mesa's EGL " \
                      "with scripts/setup); skipping";                                       \
    }                                                                                        \
  } while (false)

}  // namespace neurohex::render::testing
