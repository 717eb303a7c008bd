/// neurohex: the command line. Exit codes: 0 success, 1 failed experiment or numerical
/// blow-up, 2 bad input (see docs/cli.md).
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"
#include "neurohex/core/error.hpp"
#include "neurohex/sim/model_loader.hpp"

namespace neurohex::cli {

std::vector<CommandFactory>& command_factories() {
  static std::vector<CommandFactory> factories;
  return factories;
}

namespace {
int g_exit_code = kExitOk;

std::vector<CLI::App*> subcommands(CLI::App& parent) {
  return parent.get_subcommands([](CLI::App*) { return true; });
}

std::string command_names(CLI::App& parent) {
  std::string names;
  for (const CLI::App* sub : subcommands(parent)) {
    if (!names.empty()) names += ", ";
    names += sub->get_name();
  }
  return names;
}

/// The leading words of argv must name commands, and a command that needs a sub-command must
/// get one (CLI11 alone says only "A subcommand is required", for `neurohex fly` too).
void check_command_names(CLI::App& app, int argc, const char* const* argv) {
  CLI::App* level = &app;
  std::string path = "neurohex";
  int i = 1;
  for (; i < argc && argv[i][0] != '-' && !subcommands(*level).empty(); ++i) {
    const auto subs = subcommands(*level);
    const auto it = std::find_if(subs.begin(), subs.end(),
                                 [&](const CLI::App* sub) { return sub->get_name() == argv[i]; });
    if (it == subs.end()) {
      throw InputError(
          fmt::format("{} {}: unknown command; valid: {}", path, argv[i], command_names(*level)));
    }
    path += " " + (*it)->get_name();
    level = *it;
  }
  if (i == argc && level->get_require_subcommand_min() > 0) {
    throw InputError(fmt::format("{}: give a command: {}", path, command_names(*level)));
  }
}
/// Flushes standard output (fmt and iostream) and turns a write error into exit 1: a result that
/// did not reach its reader (a full disk, `> /dev/full`, a closed stdout) is not a success.
int flushed(int code) {
  std::cout.flush();
  const bool failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || !std::cout;
  if (!failed) return code;
  const int err = errno;
  fmt::print(stderr, "error: cannot write the output to standard output: {}\n",
             err != 0 ? std::strerror(err) : "write error");
  return kExitFailed;
}
}  // namespace

void set_exit_code(int code) {
  g_exit_code = code;
}
int exit_code() {
  return g_exit_code;
}

}  // namespace neurohex::cli

int main(int argc, char** argv) {
  using namespace neurohex;
  CLI::App app{"neurohex: a hexapod that walks with a CPG, reservoir forward models and reflexes"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "neurohex 0.1.0");
  for (const auto& factory : cli::command_factories()) factory(app);
  sim::install_mujoco_handlers();
  errno = 0;
  try {
    cli::check_command_names(app, argc, argv);
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return cli::flushed(code == 0 ? kExitOk : kExitBadInput);
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return cli::flushed(kExitBadInput);
  } catch (const NumericalError& e) {
    fmt::print(stderr, "numerical failure: {}\n", e.what());
    return cli::flushed(kExitFailed);
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return cli::flushed(kExitFailed);
  }
  return cli::flushed(cli::exit_code());
}
