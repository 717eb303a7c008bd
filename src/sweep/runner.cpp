#include "neurohex/sweep/runner.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>

#include "neurohex/core/atomic_file.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/core/series_io.hpp"
#include "neurohex/sweep/results.hpp"

extern char** environ;

namespace neurohex::sweep {

namespace fs = std::filesystem;

namespace {
constexpr int kExitOk = 0;
constexpr int kExitFailedRun = 1;
constexpr int kExitBadInput = 2;
constexpr const char* kPointConfig = "sweep_point_config.yaml";
constexpr const char* kLogFile = "log.txt";

struct Running {
  RunPoint point;
  fs::path tmp;
};

std::vector<std::string> run_arguments(const SweepSpec& spec, const RunPoint& point,
                                       const fs::path& tmp) {
  std::vector<std::string> args = {"run", "--scenario", spec.scenario};
  if (!spec.gait.empty()) args.insert(args.end(), {"--gait", spec.gait});
  if (spec.steps > 0) args.insert(args.end(), {"--steps", std::to_string(spec.steps)});
  args.insert(args.end(), {"--seed", std::to_string(point.seed), "--config",
                           (tmp / kPointConfig).string(), "--out", tmp.string()});
  args.insert(args.end(), spec.args.begin(), spec.args.end());
  return args;
}

nlohmann::json point_json(const SweepSpec& spec, const RunPoint& point) {
  nlohmann::json params = nlohmann::json::array();
  for (std::size_t i = 0; i < spec.parameters.size(); ++i) {
    params.push_back({spec.parameters[i].key, point.values[i]});
  }
  return {{"id", point.id},
          {"index", point.index},
          {"seed", point.seed},
          {"scenario", spec.scenario},
          {"parameters", params}};
}

/// The child's half of spawn_run, between fork and exec: async-signal-safe calls only. On
/// failure it sends errno through report_fd and exits.
[[noreturn]] void exec_child(const char* exe, char* const* argv, const char* log, int report_fd,
                             pid_t sweep) {
  // A run dies with its sweep: a sweep killed with SIGKILL must leave no run writing on.
  const bool ok = ::prctl(PR_SET_PDEATHSIG, SIGKILL) == 0 && ::getppid() == sweep;
  const int in = ok ? ::open("/dev/null", O_RDONLY | O_CLOEXEC) : -1;
  const int out = in >= 0 ? ::open(log, O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644) : -1;
  if (out >= 0 && ::dup2(in, STDIN_FILENO) >= 0 && ::dup2(out, STDOUT_FILENO) >= 0 &&
      ::dup2(out, STDERR_FILENO) >= 0) {
    ::execve(exe, argv, environ);
  }
  const int err = ok ? errno : ESRCH;
  [[maybe_unused]] const ssize_t sent = ::write(report_fd, &err, sizeof err);
  ::_exit(kExitSpawnFailed);
}

/// Starts `exe args` with stdin from /dev/null and stdout + stderr into log. Throws InputError
/// when it cannot be started (the child reports exec's errno through a close-on-exec pipe).
pid_t spawn_run(const fs::path& exe, const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> argv_text = {exe.string()};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0)
    throw NumericalError(fmt::format("pipe failed: {}", std::strerror(errno)));
  const pid_t sweep = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(exe.c_str(), argv.data(), log.c_str(), report[1], sweep);
  ::close(report[1]);
  int err = 0;
  const ssize_t got = pid < 0 ? 0 : ::read(report[0], &err, sizeof err);
  ::close(report[0]);
  if (pid < 0) throw NumericalError(fmt::format("fork failed: {}", std::strerror(errno)));
  if (got == static_cast<ssize_t>(sizeof err)) {
    ::waitpid(pid, nullptr, 0);
    throw InputError(fmt::format("cannot start {}: {}", exe.string(), std::strerror(err)));
  }
  return pid;
}

std::string last_lines(const fs::path& log) {
  std::string text;
  try {
    text = read_text_file(log);
  } catch (const InputError&) {
    return "(no log)";
  }
  const auto cut = text.size() > 600 ? text.size() - 600 : 0;
  return text.substr(cut);
}

/// Removes the `.tmp-*` folders of interrupted sweeps; best effort (a folder that cannot be
/// removed now is never read and is tried again next time).
void remove_stale_temporaries(const fs::path& runs) {
  std::error_code ec;
  for (fs::directory_iterator it(runs, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->path().filename().string().rfind(".tmp-", 0) != 0) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

/// A point is done only when its folder holds a complete run (both JSON files parse).
bool finished(const fs::path& runs, const RunPoint& p) {
  const auto row = read_complete_run(runs / p.id);
  return row && row->id == p.id;
}

class Pool {
 public:
  Pool(const SweepSpec& spec, const RunnerOptions& options)
      : spec_(spec), options_(options), runs_(options.out_dir / "runs") {}

  void start(const RunPoint& point) {
    const fs::path tmp = runs_ / fmt::format(".tmp-{}-{}", point.id, ::getpid());
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    YAML::Emitter out;
    out << point_config(spec_, point);
    write_file_atomically(tmp / kPointConfig, std::string(out.c_str()) + "\n");
    write_file_atomically(tmp / "point.json", point_json(spec_, point).dump(2) + "\n");
    const pid_t pid =
        spawn_run(options_.executable, run_arguments(spec_, point, tmp), tmp / kLogFile);
    running_[pid] = {point, tmp};
  }

  /// Waits for one run; returns its exit code (−1 = crashed) and moves its folder into place.
  int wait_one() {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) throw NumericalError(fmt::format("waitpid failed: {}", std::strerror(errno)));
    const auto it = running_.find(pid);
    if (it == running_.end()) return wait_one();
    const Running r = it->second;
    running_.erase(it);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return settle(r, code);
  }

  std::size_t busy() const { return running_.size(); }
  const std::string& bad_input() const { return bad_input_; }
  std::size_t crashed() const { return crashed_; }

 private:
  int settle(const Running& r, int code) {
    const bool result = code == kExitOk || code == kExitFailedRun;
    if (result && read_complete_run(r.tmp)) {
      fs::remove_all(runs_ / r.point.id);
      fs::rename(r.tmp, runs_ / r.point.id);
      return code;
    }
    if (code == kExitBadInput) {
      bad_input_ = fmt::format("run {} (seed {}) rejected its input:\n{}", r.point.id, r.point.seed,
                               last_lines(r.tmp / kLogFile));
      fs::remove_all(r.tmp);
      return code;
    }
    const fs::path kept = runs_ / fmt::format(".crashed-{}", r.point.id);
    fs::remove_all(kept);
    fs::rename(r.tmp, kept);
    ++crashed_;
    fmt::print(stderr, "\nsweep: run {} ended without a result (exit {}); log: {}\n", r.point.id,
               code, (kept / kLogFile).string());
    return -1;
  }

  const SweepSpec& spec_;
  const RunnerOptions& options_;
  fs::path runs_;
  std::map<pid_t, Running> running_;
  std::string bad_input_;
  std::size_t crashed_ = 0;
};

void progress(const RunnerOptions& o, const SweepOutcome& s) {
  if (!o.progress) return;
  fmt::print(stderr, "\rsweep: {}/{} done ({} skipped, {} failed experiments)", s.skipped + s.ran,
             s.total, s.skipped, s.failed);
}
}  // namespace

SweepOutcome run_sweep(const SweepSpec& spec, const std::vector<RunPoint>& points,
                       const RunnerOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path runs = options.out_dir / "runs";
  fs::create_directories(runs);
  remove_stale_temporaries(runs);
  SweepOutcome outcome;
  outcome.total = points.size();
  std::vector<RunPoint> todo;
  for (const auto& p : points) {
    if (finished(runs, p)) {
      ++outcome.skipped;
    } else {
      todo.push_back(p);
    }
  }
  Pool pool(spec, options);
  std::size_t next = 0;
  progress(options, outcome);
  while (next < todo.size() || pool.busy() > 0) {
    while (pool.bad_input().empty() && next < todo.size() &&
           pool.busy() < static_cast<std::size_t>(options.jobs)) {
      pool.start(todo[next++]);
    }
    const int code = pool.wait_one();
    if (code == kExitOk || code == kExitFailedRun) {
      ++outcome.ran;
      if (code == kExitFailedRun) ++outcome.failed;
      write_results({options.out_dir}, options.out_dir);
    }
    progress(options, outcome);
    if (!pool.bad_input().empty() && pool.busy() == 0) break;
  }
  if (options.progress) fmt::print(stderr, "\n");
  write_results({options.out_dir}, options.out_dir);
  outcome.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!pool.bad_input().empty()) throw InputError(pool.bad_input());
  if (pool.crashed() > 0) {
    throw NumericalError(
        fmt::format("{} run(s) crashed (kept under {}/.crashed-*); rerun the "
                    "same command to retry them",
                    pool.crashed(), runs.string()));
  }
  return outcome;
}

}  // namespace neurohex::sweep
