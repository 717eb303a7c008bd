// Runs a plot script as a child process (posix_spawn with an argv, no shell and no quoting).
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "neurohex/report/figures.hpp"

extern char** environ;

namespace neurohex::report {

namespace {

/// posix_spawn's file actions, released on every path.
struct FileActions {
  posix_spawn_file_actions_t actions;
  FileActions() { posix_spawn_file_actions_init(&actions); }
  ~FileActions() { posix_spawn_file_actions_destroy(&actions); }
  FileActions(const FileActions&) = delete;
  FileActions& operator=(const FileActions&) = delete;
};

constexpr mode_t kLogMode = 0644;

}  // namespace

bool run_plot(const PlotTool& tool, const std::string& script, const std::filesystem::path& csv,
              const std::filesystem::path& png) {
  std::error_code ec;
  std::filesystem::remove(png, ec);
  const std::string log = png.string() + ".log";
  std::vector<std::string> args = {tool.python, (tool.scripts / (script + ".py")).string(),
                                   csv.string(), png.string()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  FileActions fa;
  posix_spawn_file_actions_addopen(&fa.actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, kLogMode);
  posix_spawn_file_actions_adddup2(&fa.actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  if (const int err = posix_spawnp(&pid, argv[0], &fa.actions, nullptr, argv.data(), environ)) {
    std::ofstream(log) << "cannot start " << tool.python << ": " << std::strerror(err) << "\n";
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return false;
  }
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && std::filesystem::exists(png);
  if (ok) std::filesystem::remove(log, ec);
  return ok;
}

}  // namespace neurohex::report
