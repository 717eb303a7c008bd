#pragma once
/// @file command.hpp
/// Sub-commands register themselves here; main.cpp knows none of them by name.
/// Each sub-command lives in its own cmd_<name>.cpp and adds one static Registration.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "neurohex/core/error.hpp"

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

/// The name of an enum value (from the enum_names() every config enum has).
template <class E>
std::string_view enum_text(E value) {
  for (const auto& [v, name] : enum_names(value)) {
    if (v == value) return name;
  }
  return "?";
}

/// The enum value called `text`; InputError naming the option and the valid names otherwise.
template <class E>
E parse_enum_option(std::string_view option, std::string_view text) {
  std::string valid;
  for (const auto& [v, name] : enum_names(E{})) {
    if (name == text) return v;
    if (!valid.empty()) valid += ", ";
    valid += name;
  }
  throw InputError(std::string(option) + " " + std::string(text) + ": valid: " + valid);
}

/// Adds `sweep report` to the `sweep` sub-command (cmd_sweep_report.cpp).
void add_sweep_report(CLI::App& sweep_command);

/// The exit code a sub-command reports (default 0).
void set_exit_code(int code);
int exit_code();

}  // namespace neurohex::cli
