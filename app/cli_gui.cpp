#include <iostream>

#include "app/command.h"
#include "app/error.h"

namespace qs::app {

// Not built yet: says so honestly.
void addGuiCommand(CLI::App& cli, Action& action) {
  CLI::App* cmd = cli.add_subcommand("gui", "open the live window (not built yet)");
  cmd->allow_extras();
  cmd->callback([&action] {
    action = [] {
      std::cerr << "quicksand gui: not built yet in this version\n";
      return kExitFailure;
    };
  });
}

}  // namespace qs::app
