#include "neurohex/render/video_writer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/validate.hpp"

extern char** environ;  // NOLINT: POSIX, for posix_spawn

namespace neurohex::render {

namespace {

constexpr double kMaxFps = 240.0;
constexpr int kMaxCrf = 51;  // x264's range
constexpr int kMaxVideoSide = 8192;
constexpr std::size_t kLogTailBytes = 2000;  // of ffmpeg's messages quoted in an error

bool is_executable_file(const std::filesystem::path& p) {
  struct stat info {};
  return ::stat(p.c_str(), &info) == 0 && S_ISREG(info.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

std::filesystem::path sibling(const std::filesystem::path& path, std::string_view tag) {
  return path.parent_path() /
         fmt::format(".{}.{}.{}", path.filename().string(), tag, static_cast<long>(::getpid()));
}

std::string read_tail(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  if (text.size() > kLogTailBytes) text = "..." + text.substr(text.size() - kLogTailBytes);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text.empty() ? "(no message)" : text;
}

/// Blocks SIGPIPE on this thread while writing to the pipe, so a dead ffmpeg shows up as
/// EPIPE instead of killing the process; a SIGPIPE raised meanwhile is consumed.
class SigpipeGuard {
 public:
  SigpipeGuard() {
    sigemptyset(&set_);
    sigaddset(&set_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  ~SigpipeGuard() {
    if (broken_) {
      const timespec no_wait{0, 0};
      sigtimedwait(&set_, nullptr, &no_wait);
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeGuard(const SigpipeGuard&) = delete;
  SigpipeGuard& operator=(const SigpipeGuard&) = delete;
  void mark_broken() { broken_ = true; }

 private:
  sigset_t set_{};
  sigset_t old_{};
  bool broken_ = false;
};

/// Writes everything; returns errno of a failed write (EPIPE when ffmpeg died), or 0.
int write_all(int fd, const std::uint8_t* data, std::size_t size) {
  SigpipeGuard guard;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      if (err == EPIPE) guard.mark_broken();
      return err;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return 0;
}

/// Waits for the child; returns its exit code, or 128 + signal number if it was killed.
int wait_exit_code(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

std::vector<std::string> ffmpeg_arguments(const std::filesystem::path& program,
                                          const std::filesystem::path& out, int width, int height,
                                          const VideoParams& params) {
  return {program.string(),
          "-hide_banner",
          "-nostats",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pix_fmt",
          "rgb24",
          "-s",
          fmt::format("{}x{}", width, height),
          "-r",
          fmt::format("{}", params.fps),
          "-i",
          "-",
          "-c:v",
          "libx264",
          "-preset",
          params.preset,
          "-crf",
          std::to_string(params.crf),
          "-pix_fmt",
          "yuv420p",
          "-f",
          "mp4",
          out.string()};
}

/// Starts `args` with stdin = stdin_fd, stdout = /dev/null, stderr = log_fd; returns its pid.
pid_t spawn(const std::vector<std::string>& args, int stdin_fd, int log_fd) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stdin_fd, STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int err = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) {
    throw std::runtime_error(
        fmt::format("video: cannot start {}: {}", args[0], std::strerror(err)));
  }
  return pid;
}

}  // namespace

void VideoParams::validate(std::string_view where) const {
  require_in(where, "fps", fps, 0.0, kMaxFps, Bounds::OpenLow);
  require_in(where, "crf", crf, 0, kMaxCrf);
  if (preset.empty()) throw InputError(fmt::format("{}: preset must not be empty", where));
}

std::filesystem::path find_program(std::string_view name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string_view::npos) {
    return is_executable_file(name) ? std::filesystem::path(name) : std::filesystem::path();
  }
  const char* path_env = std::getenv("PATH");
  std::string_view dirs = path_env != nullptr ? path_env : "/usr/bin:/bin";
  while (true) {
    const auto colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (is_executable_file(candidate)) return candidate;
    if (colon == std::string_view::npos) return {};
    dirs.remove_prefix(colon + 1);
  }
}

void require_ffmpeg(const VideoParams& params) {
  if (find_program(params.ffmpeg).empty()) {
    throw InputError(fmt::format("{} not found: install it with scripts/setup", params.ffmpeg));
  }
}

VideoWriter::VideoWriter(const std::filesystem::path& path, int width, int height,
                         const VideoParams& params)
    : path_(write_destination(path)), width_(width), height_(height) {
  constexpr std::string_view where = "video";
  params.validate(where);
  require_in(where, "width", width, 2, kMaxVideoSide);
  require_in(where, "height", height, 2, kMaxVideoSide);
  if (width % 2 != 0 || height % 2 != 0) {
    throw InputError(
        fmt::format("video: {}x{} must have even width and height (yuv420p)", width, height));
  }
  require_ffmpeg(params);
  require_writable(path);
  const auto program = find_program(params.ffmpeg);
  tmp_path_ = sibling(path_, "part");
  log_path_ = sibling(path_, "log");
  int fds[2] = {-1, -1};
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    throw std::runtime_error(fmt::format("video: pipe failed: {}", std::strerror(errno)));
  }
  const int log_fd = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0) {
    const int err = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    throw InputError(fmt::format("{}: cannot write here: {}", path.string(), std::strerror(err)));
  }
  try {
    pid_ = spawn(ffmpeg_arguments(program, tmp_path_, width, height, params), fds[0], log_fd);
  } catch (...) {
    ::close(fds[0]);
    ::close(fds[1]);
    ::close(log_fd);
    ::unlink(log_path_.c_str());
    throw;
  }
  ::close(fds[0]);
  ::close(log_fd);
  pipe_fd_ = fds[1];
}

VideoWriter::~VideoWriter() {
  abort_encoding();
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept
    : path_(std::move(other.path_)),
      tmp_path_(std::move(other.tmp_path_)),
      log_path_(std::move(other.log_path_)),
      width_(other.width_),
      height_(other.height_),
      pipe_fd_(std::exchange(other.pipe_fd_, -1)),
      pid_(std::exchange(other.pid_, -1)),
      frames_(other.frames_) {}

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    abort_encoding();
    path_ = std::move(other.path_);
    tmp_path_ = std::move(other.tmp_path_);
    log_path_ = std::move(other.log_path_);
    width_ = other.width_;
    height_ = other.height_;
    pipe_fd_ = std::exchange(other.pipe_fd_, -1);
    pid_ = std::exchange(other.pid_, -1);
    frames_ = other.frames_;
  }
  return *this;
}

void VideoWriter::write_frame(const RgbImage& frame) {
  if (pid_ < 0) throw std::logic_error("video: write_frame after close");
  if (frame.width != width_ || frame.height != height_ ||
      frame.pixels.size() != static_cast<std::size_t>(width_) * height_ * kRgbChannels) {
    throw InputError(fmt::format("video: frame is {}x{}, the video is {}x{}", frame.width,
                                 frame.height, width_, height_));
  }
  const int err = write_all(pipe_fd_, frame.pixels.data(), frame.pixels.size());
  if (err == 0) {
    ++frames_;
    return;
  }
  ::close(std::exchange(pipe_fd_, -1));
  const int code = wait_exit_code(static_cast<pid_t>(std::exchange(pid_, -1)));
  const std::string log = read_tail(log_path_);
  ::unlink(tmp_path_.c_str());
  ::unlink(log_path_.c_str());
  throw std::runtime_error(fmt::format("video {}: ffmpeg stopped after {} frames (exit {}, {}): {}",
                                       path_.string(), frames_, code, std::strerror(err), log));
}

void VideoWriter::close() {
  if (pid_ < 0) return;
  ::close(std::exchange(pipe_fd_, -1));
  const int code = wait_exit_code(static_cast<pid_t>(std::exchange(pid_, -1)));
  const std::string log = code == 0 ? std::string() : read_tail(log_path_);
  ::unlink(log_path_.c_str());
  if (code != 0 || frames_ == 0) {
    ::unlink(tmp_path_.c_str());
    throw std::runtime_error(
        frames_ == 0
            ? fmt::format("video {}: no frames were written", path_.string())
            : fmt::format("video {}: ffmpeg failed (exit {}): {}", path_.string(), code, log));
  }
  if (::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp_path_.c_str());
    throw InputError(
        fmt::format("{}: cannot rename into place: {}", path_.string(), std::strerror(err)));
  }
}

void VideoWriter::abort_encoding() noexcept {
  if (pipe_fd_ >= 0) ::close(std::exchange(pipe_fd_, -1));
  if (pid_ < 0) return;
  ::kill(static_cast<pid_t>(pid_), SIGTERM);
  wait_exit_code(static_cast<pid_t>(std::exchange(pid_, -1)));
  ::unlink(tmp_path_.c_str());
  ::unlink(log_path_.c_str());
}

long VideoWriter::frames_written() const {
  return frames_;
}
const std::filesystem::path& VideoWriter::path() const {
  return path_;
}

}  // namespace neurohex::render
