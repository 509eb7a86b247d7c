// Each subcommand registers itself on the command line through one function in its own file
// (cli_*.cpp), returning the action to run when it was chosen. main.cpp only wires them.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace qs::app {

using Action = std::function<int()>;

// Adds the subcommand to `cli`; when parsing chose it, `action` is set to what runs it.
void addBenchCommand(CLI::App& cli, Action& action);
void addRunCommand(CLI::App& cli, Action& action);
void addGuiCommand(CLI::App& cli, Action& action);
void addScenariosCommand(CLI::App& cli, Action& action);
void addValidateCommand(CLI::App& cli, Action& action);

}  // namespace qs::app
