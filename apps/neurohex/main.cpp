/// neurohex: the command line. Exit codes: 0 success, 1 failed experiment or numerical
/// blow-up, 2 bad input (see docs/cli.md).
#include <fmt/format.h>

#include <exception>

#include "command.hpp"
#include "neurohex/core/error.hpp"

namespace neurohex::cli {

std::vector<CommandFactory>& command_factories() {
  static std::vector<CommandFactory> factories;
  return factories;
}

namespace {
int g_exit_code = kExitOk;
}
void set_exit_code(int code) { g_exit_code = code; }
int exit_code() { return g_exit_code; }

}  // namespace neurohex::cli

int main(int argc, char** argv) {
  using namespace neurohex;
  CLI::App app{
      "neurohex: a hexapod that walks with a CPG, reservoir forward models and reflexes"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "neurohex 0.1.0");
  for (const auto& factory : cli::command_factories()) factory(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  } catch (const InputError& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitBadInput;
  } catch (const NumericalError& e) {
    fmt::print(stderr, "numerical failure: {}\n", e.what());
    return kExitFailed;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return kExitFailed;
  }
  return cli::exit_code();
}
