#include <iostream>

#include "app/command.h"
#include "app/error.h"

namespace qs::app {

// Not built yet: says so honestly.
void addScenariosCommand(CLI::App& cli, Action& action) {
  CLI::App* cmd = cli.add_subcommand("scenarios", "list the built-in scenarios (not built yet)");
  cmd->allow_extras();
  cmd->callback([&action] {
    action = [] {
      std::cerr << "quicksand scenarios: not built yet in this version\n";
      return kExitFailure;
    };
  });
}

}  // namespace qs::app
