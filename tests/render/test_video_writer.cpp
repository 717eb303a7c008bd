#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "neurohex/core/error.hpp"
#include "neurohex/render/video_writer.hpp"
#include "temp_dir.hpp"
#include "test_scene.hpp"

namespace neurohex::render {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

RgbImage solid(int width, int height, std::uint8_t level) {
  RgbImage image;
  image.resize(width, height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    image.pixels[i] = static_cast<std::uint8_t>(level + 40 * (i % 3));
  }
  return image;
}

/// Frames counted by decoding with ffprobe; -1 when ffprobe is not installed.
long ffprobe_frame_count(const std::filesystem::path& video) {
  if (find_program("ffprobe").empty()) return -1;
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames "
      "-of csv=p=0 '" +
      video.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  long frames = -1;
  if (std::fscanf(pipe, "%ld", &frames) != 1) frames = -2;
  ::pclose(pipe);
  return frames;
}

TEST(VideoWriter, WritesAnMp4WithEveryFrame) {
  testing::TempDir dir("video");
  const auto path = dir.path() / "out.mp4";
  constexpr int kFrames = 12;
  VideoWriter video(path, kWidth, kHeight);
  for (int i = 0; i < kFrames; ++i)
    video.write_frame(solid(kWidth, kHeight, static_cast<std::uint8_t>(10 * i)));
  EXPECT_FALSE(std::filesystem::exists(path)) << "the video appeared before close()";
  video.close();
  EXPECT_EQ(video.frames_written(), kFrames);
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_GT(std::filesystem::file_size(path), 0u);
  EXPECT_EQ(dir.entries(), 1) << "temporary or log files were left behind";
  const long frames = ffprobe_frame_count(path);
  if (frames == -1) {
    std::printf("ffprobe not installed: frame count not checked\n");
  } else {
    EXPECT_EQ(frames, kFrames);
  }
}

TEST(VideoWriter, MissingFfmpegIsBadInputWithAHint) {
  testing::TempDir dir("video_missing");
  VideoParams params;
  params.ffmpeg = "ffmpeg-that-does-not-exist-neurohex";
  try {
    VideoWriter video(dir.path() / "out.mp4", kWidth, kHeight, params);
    FAIL() << "no error for a missing ffmpeg";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not found: install it with scripts/setup"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(require_ffmpeg(params), InputError);
  EXPECT_NO_THROW(require_ffmpeg());
  EXPECT_EQ(dir.entries(), 0);
}

TEST(VideoWriter, RejectsOddSizesWrongFramesAndUnwritableFolders) {
  testing::TempDir dir("video_bad");
  EXPECT_THROW(VideoWriter(dir.path() / "a.mp4", 63, 48), InputError);
  EXPECT_THROW(VideoWriter(dir.path() / "a.mp4", 64, 0), InputError);
  EXPECT_THROW(VideoWriter("/nonexistent_folder_neurohex/a.mp4", 64, 48), InputError);
  VideoParams bad_fps;
  bad_fps.fps = 0.0;
  EXPECT_THROW(VideoWriter(dir.path() / "a.mp4", 64, 48, bad_fps), InputError);
  VideoWriter video(dir.path() / "a.mp4", kWidth, kHeight);
  EXPECT_THROW(video.write_frame(solid(kWidth, kHeight + 2, 0)), InputError);
}

TEST(VideoWriter, AbandonedVideoLeavesNoFile) {
  testing::TempDir dir("video_abandoned");
  {
    VideoWriter video(dir.path() / "out.mp4", kWidth, kHeight);
    video.write_frame(solid(kWidth, kHeight, 0));
  }  // destroyed without close(), as when an exception unwinds a run
  EXPECT_EQ(dir.entries(), 0);
}

TEST(VideoWriter, FailingFfmpegIsReportedAndLeavesNoFile) {
  testing::TempDir dir("video_failing");
  VideoParams params;
  params.preset = "no-such-preset";  // x264 refuses it
  const auto path = dir.path() / "out.mp4";
  EXPECT_THROW(
      {
        VideoWriter video(path, kWidth, kHeight, params);
        for (int i = 0; i < 200; ++i) video.write_frame(solid(kWidth, kHeight, 0));
        video.close();
      },
      std::runtime_error);
  EXPECT_EQ(dir.entries(), 0);
}

TEST(VideoWriter, RenderedFramesBecomeAVideo) {
  NEUROHEX_REQUIRE_EGL();
  testing::Scene scene;
  constexpr int kW = 160;
  constexpr int kH = 120;
  constexpr int kFrames = 27;
  Renderer renderer(scene.model, kW, kH);
  testing::TempDir dir("video_render");
  const auto path = dir.path() / "scene.mp4";
  VideoWriter video(path, kW, kH);
  CameraParams camera;
  camera.mode = CameraMode::Fixed;
  camera.distance_m = 3.0;
  RgbImage frame;
  for (int i = 0; i < kFrames; ++i) {
    scene.move_box(0.02 * i, 0.0);
    renderer.render_into(scene.model, scene.data, camera, frame);
    video.write_frame(frame);
  }
  video.close();
  ASSERT_TRUE(std::filesystem::exists(path));
  const long frames = ffprobe_frame_count(path);
  if (frames != -1) {
    EXPECT_EQ(frames, kFrames);
  }
}

}  // namespace
}  // namespace neurohex::render
