#include "neurohex/experiment/recorder.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdio>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/render/png_writer.hpp"

namespace neurohex::experiment {

SnapshotRequest parse_snapshot(std::string_view text) {
  const auto colon = text.find(':');
  const auto bad = [&](std::string_view why) {
    return InputError(
        fmt::format("--snapshot '{}': {} (expected STEP:FILE.png, STEP ≥ 0)", text, why));
  };
  if (colon == std::string_view::npos || colon == 0) throw bad("no step");
  SnapshotRequest r;
  const auto* first = text.data();
  const auto [end, ec] = std::from_chars(first, first + colon, r.step);
  if (ec != std::errc{} || end != first + colon || r.step < 0) throw bad("bad step");
  r.file = std::string(text.substr(colon + 1));
  if (r.file.empty()) throw bad("no file");
  if (r.file.extension() != ".png") throw bad("the file must end in .png");
  return r;
}

Recorder::Recorder(const RecorderParams& params, std::optional<std::filesystem::path> video,
                   std::vector<SnapshotRequest> snapshots)
    : params_(params), snapshots_(std::move(snapshots)) {
  params_.camera.validate("recorder.camera");
  params_.render.validate("recorder.render");
  for (const auto& s : snapshots_) require_writable(s.file);
  if (video) {
    video_ =
        std::make_unique<render::VideoWriter>(*video, params_.width, params_.height, params_.video);
  }
}

Recorder::~Recorder() = default;

void Recorder::on_step(sim::World& world, long step) {
  last_step_ = step;
  bool snap = false;
  for (const auto& s : snapshots_) snap = snap || s.step == step;
  if (!video_ && !snap) return;
  if (!renderer_) {
    renderer_ = std::make_unique<render::Renderer>(world.model(), params_.width, params_.height,
                                                   params_.render);
  }
  renderer_->render_into(world.model(), world.data(), params_.camera, frame_);
  if (video_) video_->write_frame(frame_);
  for (const auto& s : snapshots_) {
    if (s.step != step) continue;
    render::write_png(s.file, frame_);
    written_.push_back(s);
  }
}

namespace {
bool was_written(const std::vector<SnapshotRequest>& written, const SnapshotRequest& s) {
  for (const auto& w : written) {
    if (w.step == s.step && w.file == s.file) return true;
  }
  return false;
}

nlohmann::json snapshot_list(const std::vector<SnapshotRequest>& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : list) out.push_back({{"step", s.step}, {"file", s.file.string()}});
  return out;
}
}  // namespace

void Recorder::finish() {
  if (video_) video_->close();
  for (const auto& s : snapshots_) {
    if (was_written(written_, s)) continue;
    fmt::print(stderr,
               "warning: --snapshot {}:{} not written: the run ended at step {} (the goal was "
               "reached, the robot flipped or the simulation failed; --keep-going walks on)\n",
               s.step, s.file.string(), last_step_);
  }
}

void Recorder::add_summary(nlohmann::json& summary) const {
  if (snapshots_.empty()) return;
  std::vector<SnapshotRequest> skipped;
  for (const auto& s : snapshots_) {
    if (!was_written(written_, s)) skipped.push_back(s);
  }
  summary["snapshots"] = {{"written", snapshot_list(written_)},
                          {"skipped", snapshot_list(skipped)}};
}

long Recorder::frames_written() const {
  return video_ ? video_->frames_written() : 0;
}

}  // namespace neurohex::experiment
