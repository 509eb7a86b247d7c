// `quicksand scenarios`: the built-in scenarios with their one-line descriptions.
#include <algorithm>
#include <cstdio>

#include "app/cli/command.h"
#include "app/sim/error.h"
#include "app/io/scenario_file.h"

namespace qs::app {

void addScenariosCommand(CLI::App& cli, Action& action) {
  CLI::App* cmd = cli.add_subcommand("scenarios", "list the built-in scenarios");
  cmd->callback([&action] {
    action = [] {
      int width = 0;
      for (const std::string& name : builtinScenarios()) {
        width = std::max(width, static_cast<int>(name.size()));
      }
      for (const std::string& name : builtinScenarios()) {
        std::printf("%-*s  %s\n", width, name.c_str(), builtinDescription(name).c_str());
      }
      return kExitOk;
    };
  });
}

}  // namespace qs::app
