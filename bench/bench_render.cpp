/// Offscreen rendering speed (frames per second) on this machine's renderer (Mesa llvmpipe on
/// a machine without GPU). Run: build-*/bench/bench_render  — the "fps" counter is the result.
///
/// The scene stands in for the hexapod: a floor, two lights, and 44 capsules/boxes arranged
/// like two body segments with six three-segment legs plus feet.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>

#include "neurohex/render/renderer.hpp"
#include "neurohex/render/video_writer.hpp"

namespace {

using neurohex::render::CameraParams;
using neurohex::render::Renderer;
using neurohex::render::RenderParams;
using neurohex::render::RgbImage;

constexpr int kLegs = 6;
constexpr int kSegmentsPerLeg = 3;

std::string hexapod_like_xml(bool shadows) {
  const char* cast = shadows ? "true" : "false";
  std::ostringstream xml;
  xml << "<mujoco><worldbody>"
      << "<light pos='0 0 3' dir='0 0 -1' castshadow='" << cast << "'/>"
      << "<light pos='2 -2 3' dir='-1 1 -1.5' castshadow='" << cast << "'/>"
      << "<geom type='plane' size='10 10 0.1' rgba='0.5 0.55 0.6 1'/>"
      << "<body name='robot' pos='0 0 0.15'><freejoint/>"
      << "<geom type='box' size='0.1 0.06 0.03' rgba='0.2 0.3 0.8 1'/>"
      << "<geom type='box' size='0.08 0.06 0.03' pos='-0.2 0 0' rgba='0.2 0.3 0.8 1'/>";
  for (int leg = 0; leg < kLegs; ++leg) {
    const double x = -0.25 + 0.12 * (leg % 3);
    const double side = leg < 3 ? 1.0 : -1.0;
    for (int s = 0; s < kSegmentsPerLeg; ++s) {
      const double y0 = side * (0.06 + 0.05 * s);
      xml << "<geom type='capsule' size='0.012' fromto='" << x << ' ' << y0 << " 0 " << x << ' '
          << y0 + side * 0.05 << ' ' << -0.04 * s << "' rgba='0.8 0.8 0.8 1'/>"
          << "<geom type='sphere' size='0.015' pos='" << x << ' ' << y0 << " 0' rgba='1 0.5 0 1'/>";
    }
  }
  xml << "</body></worldbody></mujoco>";
  return xml.str();
}

struct Scene {
  explicit Scene(bool shadows) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("neurohex_bench_render_" + std::to_string(::getpid()) + ".xml");
    std::ofstream(path) << hexapod_like_xml(shadows);
    char error[1000] = "";
    model = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
    std::filesystem::remove(path);
    if (model == nullptr) throw std::runtime_error(error);
    data = mj_makeData(model);
    mj_forward(model, data);
  }
  ~Scene() {
    mj_deleteData(data);
    mj_deleteModel(model);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  mjModel* model = nullptr;
  mjData* data = nullptr;
};

void set_fps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

/// Args: width, height, shadows (0/1), multisample anti-aliasing samples.
void BM_Render(benchmark::State& state) {
  const bool shadows = state.range(2) != 0;
  Scene scene(shadows);
  RenderParams params;
  params.shadows = shadows;
  params.samples = static_cast<int>(state.range(3));
  Renderer renderer(scene.model, static_cast<int>(state.range(0)), static_cast<int>(state.range(1)),
                    params);
  const CameraParams camera;  // tracking body 1 (the robot)
  RgbImage frame;
  for (auto _ : state) {
    renderer.render_into(scene.model, scene.data, camera, frame);
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  set_fps(state);
}
BENCHMARK(BM_Render)
    ->ArgNames({"w", "h", "shadows", "samples"})
    ->Args({640, 480, 0, 0})  // the defaults: no shadows, no MSAA
    ->Args({640, 480, 0, 4})
    ->Args({640, 480, 1, 0})
    ->Args({640, 480, 1, 4})
    ->Args({320, 240, 0, 0})
    ->Args({1280, 720, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// Render + H.264 encoding in the ffmpeg child at 640×480 with the defaults: a `--video` run
/// minus the physics. The camera turns 1° per frame so that every frame differs.
void BM_RenderAndEncode640x480(benchmark::State& state) {
  if (neurohex::render::find_program("ffmpeg").empty()) {
    state.SkipWithError("ffmpeg not installed");
    return;
  }
  Scene scene(false);
  Renderer renderer(scene.model, 640, 480);
  const auto path = std::filesystem::temp_directory_path() /
                    ("neurohex_bench_" + std::to_string(::getpid()) + ".mp4");
  auto video = std::make_unique<neurohex::render::VideoWriter>(path, 640, 480);
  CameraParams camera;
  RgbImage frame;
  for (auto _ : state) {
    camera.azimuth_deg += 1.0;
    renderer.render_into(scene.model, scene.data, camera, frame);
    video->write_frame(frame);
  }
  video->close();
  std::filesystem::remove(path);
  set_fps(state);
}
BENCHMARK(BM_RenderAndEncode640x480)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
