#include "neurohex/core/folder_lock.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <string>

#include "neurohex/core/error.hpp"

namespace neurohex {

namespace {
constexpr std::size_t kHostNameLength = 256;
constexpr std::size_t kHolderTextLength = 512;

std::string host_name() {
  std::array<char, kHostNameLength> name{};
  if (::gethostname(name.data(), name.size() - 1) != 0) return "unknown host";
  return name.data();
}

std::string read_holder(int fd) {
  std::array<char, kHolderTextLength> text{};
  const ssize_t n = ::pread(fd, text.data(), text.size() - 1, 0);
  if (n <= 0) return "a process that has not written its name yet";
  std::string s(text.data(), static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return printable(s);
}

void write_holder(int fd) {
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  const std::string text =
      fmt::format("pid {} on host {}, since unix time {}\n", static_cast<long>(::getpid()),
                  host_name(), static_cast<long long>(now));
  if (::ftruncate(fd, 0) == 0) {
    [[maybe_unused]] const ssize_t n = ::pwrite(fd, text.data(), text.size(), 0);
  }
}
}  // namespace

FolderLock::FolderLock(const std::filesystem::path& dir, std::string_view what) {
  const auto path = dir / kFolderLockName;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd_ < 0) {
    throw InputError(fmt::format("{}: cannot create the lock file {}: {}", what, path.string(),
                                 std::strerror(errno)));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string holder = err == EWOULDBLOCK ? read_holder(fd_) : std::strerror(err);
    ::close(fd_);
    fd_ = -1;
    throw InputError(fmt::format(
        "{}: the folder is in use by another neurohex ({}); wait for it to finish or use another "
        "folder",
        what, holder));
  }
  write_holder(fd_);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace neurohex
