#include "neurohex/core/atomic_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "neurohex/core/error.hpp"

namespace neurohex {

namespace {
std::filesystem::path temp_sibling(const std::filesystem::path& path) {
  return path.parent_path() /
         fmt::format(".{}.tmp.{}", path.filename().string(), static_cast<long>(::getpid()));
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
}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view content) {
  const auto tmp = temp_sibling(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    throw InputError(
        fmt::format("{}: cannot write here: {}", path.string(), std::strerror(errno)));
  }
  try {
    write_all(fd, content, tmp);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::fsync(fd);
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw InputError(fmt::format("{}: cannot rename into place: {}", path.string(),
                                 std::strerror(err)));
  }
}

void require_writable(const std::filesystem::path& path) {
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw InputError(fmt::format("{}: folder {} does not exist", path.string(), dir.string()));
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(fmt::format("{}: folder {} is not writable", path.string(), dir.string()));
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(fmt::format("{}: is a folder, expected a file", path.string()));
  }
}

}  // namespace neurohex
