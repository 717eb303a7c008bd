#pragma once
/// @file command.hpp
/// Sub-commands register themselves here; main.cpp knows none of them by name.
/// Each sub-command lives in its own cmd_<name>.cpp and adds one static Registration.
#include <CLI/CLI.hpp>

#include <functional>
#include <vector>

namespace neurohex::cli {

/// Adds a sub-command to the app. The callback set on the sub-command does the work and may
/// throw InputError (exit 2) or NumericalError (exit 1); it returns its exit code through
/// set_exit_code().
using CommandFactory = std::function<void(CLI::App& app)>;

std::vector<CommandFactory>& command_factories();

struct Registration {
  explicit Registration(CommandFactory factory) {
    command_factories().push_back(std::move(factory));
  }
};

/// The exit code a sub-command reports (default 0).
void set_exit_code(int code);
int exit_code();

}  // namespace neurohex::cli
