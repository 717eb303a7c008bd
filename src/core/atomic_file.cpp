#include "neurohex/core/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <string>

#include "neurohex/core/error.hpp"

namespace neurohex {

namespace {
/// A temporary sibling is named ".<file name><kTempMarker><pid of the writer>".
constexpr std::string_view kTempMarker = ".tmp.";

std::string temp_prefix(const std::filesystem::path& path) {
  return fmt::format(".{}{}", path.filename().string(), kTempMarker);
}

std::filesystem::path temp_sibling(const std::filesystem::path& path) {
  return path.parent_path() / fmt::format("{}{}", temp_prefix(path), static_cast<long>(::getpid()));
}

/// True when `pid` names no live process (kill(pid, 0) with ESRCH): its temporary file is
/// left over from a process that was killed before it could rename it into place.
bool writer_is_gone(std::string_view pid_text) {
  long pid = 0;
  const auto [end, ec] = std::from_chars(pid_text.data(), pid_text.data() + pid_text.size(), pid);
  if (ec != std::errc() || end != pid_text.data() + pid_text.size() || pid <= 0) return false;
  return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

/// Removes the temporary siblings of path left by dead writers; best effort, never throws.
void remove_stale_siblings(const std::filesystem::path& path) {
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  const std::string prefix = temp_prefix(path);
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    if (writer_is_gone(std::string_view(name).substr(prefix.size()))) {
      std::error_code ignored;
      std::filesystem::remove(it->path(), ignored);
    }
  }
}

/// What a file-system entry is, in words, for a message ("a folder", "a FIFO", …).
std::string_view kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void refuse_target(const std::filesystem::path& path, std::string_view what) {
  throw InputError(fmt::format(
      "{}: exists and is {}; only a regular file (or a new name) can be written, refusing to "
      "replace it",
      path.string(), what));
}

void write_all(int fd, std::string_view content, const std::filesystem::path& tmp) {
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(fmt::format("{}: write failed: {}", tmp.string(), std::strerror(errno)));
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

/// Writes, flushes to disk and closes; the file is complete on disk when this returns.
void write_and_sync(int fd, std::string_view content, const std::filesystem::path& tmp) {
  try {
    write_all(fd, content, tmp);
  } catch (...) {
    ::close(fd);
    throw;
  }
  const bool synced = ::fsync(fd) == 0;
  const int sync_err = errno;
  const bool closed = ::close(fd) == 0;
  if (!synced || !closed) {
    throw InputError(fmt::format("{}: cannot flush to disk: {}", tmp.string(),
                                 std::strerror(synced ? errno : sync_err)));
  }
}
}  // namespace

std::filesystem::path write_destination(const std::filesystem::path& path) {
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) return path;  // the writer reports a bad folder
    throw InputError(fmt::format("{}: cannot write here: {}", path.string(), std::strerror(errno)));
  }
  if (S_ISREG(link.st_mode)) return path;
  if (S_ISDIR(link.st_mode)) {
    throw InputError(fmt::format("{}: is a folder, expected a file", path.string()));
  }
  if (!S_ISLNK(link.st_mode)) refuse_target(path, kind_of(link.st_mode));
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) {
    refuse_target(path, fmt::format("a symbolic link to nothing ({})", std::strerror(errno)));
  }
  if (!S_ISREG(target.st_mode)) {
    refuse_target(path, fmt::format("a symbolic link to {}", kind_of(target.st_mode)));
  }
  std::error_code ec;
  auto resolved = std::filesystem::canonical(path, ec);
  if (ec) {
    throw InputError(fmt::format("{}: cannot resolve the link: {}", path.string(), ec.message()));
  }
  return resolved;
}

void write_file_atomically(const std::filesystem::path& requested, std::string_view content) {
  const auto path = write_destination(requested);
  const auto tmp = temp_sibling(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(fmt::format("{}: cannot write here: {}", path.string(), std::strerror(errno)));
  }
  try {
    write_and_sync(fd, content, tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(
        fmt::format("{}: cannot rename into place: {}", path.string(), std::strerror(err)));
  }
  remove_stale_siblings(path);
}

void require_writable(const std::filesystem::path& requested) {
  const auto path = write_destination(requested);
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(fmt::format("{}: folder {} is not writable", path.string(), dir.string()));
  }
}

}  // namespace neurohex
