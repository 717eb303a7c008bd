#pragma once
/// @file recorder.hpp
/// Video and snapshots of a run: a StepObserver that renders the world offscreen (render/
/// layer: EGL, a camera following the rear segment) at the control rate, pipes every frame into
/// ffmpeg (--video) and saves chosen steps as PNG (--snapshot STEP:FILE.png).
#include <filesystem>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "neurohex/experiment/runner.hpp"
#include "neurohex/render/camera.hpp"
#include "neurohex/render/renderer.hpp"
#include "neurohex/render/video_writer.hpp"

namespace neurohex::experiment {

/// One --snapshot request: the control step (0 = right after reset) and the PNG path.
struct SnapshotRequest {
  long step = 0;
  std::filesystem::path file;
};

/// Parses "STEP:FILE.png"; throws InputError naming the option for a malformed value.
SnapshotRequest parse_snapshot(std::string_view text);

/// Image and camera settings.
struct RecorderParams {
  int width = 640;   ///< even (yuv420p)
  int height = 480;  ///< even
  render::CameraParams camera;
  render::RenderParams render;
  render::VideoParams video;
};

/// Renders on demand; the video (if any) is checked (ffmpeg present, folder writable) and
/// started in the constructor, so errors come before the simulation.
class Recorder final : public StepObserver {
 public:
  Recorder(const RecorderParams& params, std::optional<std::filesystem::path> video,
           std::vector<SnapshotRequest> snapshots);
  ~Recorder() override;
  void on_step(sim::World& world, long step) override;
  /// Closes the video; warns on stderr about every snapshot whose step the run did not reach
  /// (it ended early: goal reached, flipped, unstable).
  void finish() override;
  /// "snapshots": {"written": [{step, file}…], "skipped": [{step, file}…]} when any was asked.
  void add_summary(nlohmann::json& summary) const override;
  long frames_written() const;
  /// The snapshots written so far.
  const std::vector<SnapshotRequest>& snapshots_written() const { return written_; }

 private:
  RecorderParams params_;
  std::unique_ptr<render::VideoWriter> video_;
  std::unique_ptr<render::Renderer> renderer_;
  std::vector<SnapshotRequest> snapshots_;
  std::vector<SnapshotRequest> written_;
  long last_step_ = -1;
  render::RgbImage frame_;
};

}  // namespace neurohex::experiment
