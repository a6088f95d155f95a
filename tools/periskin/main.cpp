// periskin: the command-line entry point. Subcommands register themselves (command.h).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/core/error.h"
#include "engine/core/version.h"
#include "tools/periskin/command.h"

namespace periskin::cli {

std::vector<CommandInfo>& command_registry() {
  static std::vector<CommandInfo> commands;
  return commands;
}

}  // namespace periskin::cli

int main(int argc, char** argv) {
  using namespace periskin;
  CLI::App app{"periskin: a robot simulator with an artificial skin that learns its "
               "peripersonal space (Roncone et al., PLOS ONE 2016)",
               "periskin"};
  app.set_version_flag("--version", std::string("periskin ") + kVersion);
  app.require_subcommand(1);

  auto& commands = cli::command_registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::pair<CLI::App*, cli::CommandAction>> actions;
  for (auto& cmd : commands) {
    CLI::App* sub = app.add_subcommand(cmd.name, cmd.description);
    actions.emplace_back(sub, cmd.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    // --help and --version are successes; every other parse error is bad input.
    return rc == 0 ? 0 : 2;
  }

  try {
    for (auto& [sub, action] : actions) {
      if (sub->parsed()) return action();
    }
    return 1;
  } catch (const core::InputError& e) {
    std::cerr << "periskin: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "periskin: error: " << e.what() << "\n";
    return 1;
  }
}
