#pragma once
/// @file video_writer.hpp
/// An H.264 MP4 video made from RGB frames by an ffmpeg child process.
///
/// Frames go through a pipe into
///   ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i - -c:v libx264 -pix_fmt yuv420p -f mp4 TMP
/// where TMP is a hidden sibling of the destination (".NAME.part.PID"). close() waits for ffmpeg,
/// checks its exit status and only then renames TMP to the destination, so a run that is killed
/// or fails never leaves a complete-looking video behind (at most a ".part" file).
///
/// @code
///   neurohex::render::VideoWriter video("walk.mp4", 640, 480);   // checks ffmpeg, starts it
///   for (...) video.write_frame(frame);
///   video.close();                                              // throws if ffmpeg failed
/// @endcode
#include <filesystem>
#include <string>
#include <string_view>

#include "neurohex/core/fields.hpp"
#include "neurohex/render/image.hpp"

namespace neurohex::render {

/// Encoder options.
struct VideoParams {
  double fps = 27.0;  ///< Frames per second = the 27 Hz control rate (model.md §1), in (0, 240].
  int crf = 23;       ///< x264 constant rate factor (quality; lower = better), in [0, 51].
  std::string preset = "veryfast";  ///< x264 preset: speed against file size.
  std::string ffmpeg = "ffmpeg";    ///< Program name (searched on PATH) or path.

  /// Throws InputError naming the key and range for a bad value.
  void validate(std::string_view where) const;

  NEUROHEX_FIELDS(fps, crf, preset, ffmpeg)
};

/// Finds a program like the shell would (a name is looked up on PATH, a path is checked as
/// is); returns the empty path if it is not an executable file.
[[nodiscard]] std::filesystem::path find_program(std::string_view name);

/// Throws InputError "ffmpeg not found: install it with scripts/setup" unless the program in
/// params can be found. Call it before a long run that ends with a video.
void require_ffmpeg(const VideoParams& params = {});

/// One video being written. Move-only; the destructor without close() stops ffmpeg and deletes
/// the partial file.
class VideoWriter {
 public:
  /// Checks the arguments (width and height even and in [2, 8192]: yuv420p halves them),
  /// that ffmpeg exists (InputError as in require_ffmpeg) and that the destination folder is
  /// writable (InputError), then starts ffmpeg.
  VideoWriter(const std::filesystem::path& path, int width, int height,
              const VideoParams& params = {});
  ~VideoWriter();
  VideoWriter(VideoWriter&&) noexcept;
  VideoWriter& operator=(VideoWriter&&) noexcept;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  /// Sends one frame; it must have the writer's width and height (InputError otherwise).
  /// Throws std::runtime_error if ffmpeg has died (the message includes its last output).
  void write_frame(const RgbImage& frame);

  /// Finishes the file: closes the pipe, waits for ffmpeg, renames into place. Throws
  /// std::runtime_error with ffmpeg's message if it failed (then no video is left behind).
  /// Calling it twice is a no-op.
  void close();

  [[nodiscard]] long frames_written() const;
  [[nodiscard]] const std::filesystem::path& path() const;

 private:
  void abort_encoding() noexcept;

  std::filesystem::path path_;
  std::filesystem::path tmp_path_;
  std::filesystem::path log_path_;
  int width_ = 0;
  int height_ = 0;
  int pipe_fd_ = -1;
  int pid_ = -1;
  long frames_ = 0;
};

}  // namespace neurohex::render
