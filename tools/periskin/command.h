// Subcommands of the `periskin` CLI.
//
// Each subcommand lives in its own tools/periskin/<name>_command.cpp and registers itself
// with PERISKIN_CLI_COMMAND: the setup function receives the subcommand's CLI::App, adds
// its options, and returns the action that runs after parsing. Actions return the exit
// code (0 success, 1 failure); they may throw core::InputError (exit 2, bad input) or
// core::Error (exit 1), which main() reports as one clear message.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace periskin::cli {

using CommandAction = std::function<int()>;
using CommandSetup = std::function<CommandAction(CLI::App&)>;

struct CommandInfo {
  std::string name;
  std::string description;
  CommandSetup setup;
};

/// All registered commands, sorted by name when main() builds the CLI.
std::vector<CommandInfo>& command_registry();

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string description, CommandSetup setup) {
    command_registry().push_back({std::move(name), std::move(description), std::move(setup)});
  }
};

}  // namespace periskin::cli

#define PERISKIN_CLI_CONCAT_(a, b) a##b
#define PERISKIN_CLI_CONCAT(a, b) PERISKIN_CLI_CONCAT_(a, b)
/// PERISKIN_CLI_COMMAND("name", "one-line description", setup_function)
#define PERISKIN_CLI_COMMAND(name, description, setup)                                   \
  static const ::periskin::cli::CommandRegistrar PERISKIN_CLI_CONCAT(periskin_cli_cmd_, \
                                                                     __LINE__)(name, description, setup)
