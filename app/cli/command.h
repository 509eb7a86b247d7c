// Each subcommand registers itself on the command line through one function in its own file
// (cli_*.cpp), returning the action to run when it was chosen. main.cpp only wires them.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace qs::app {

using Action = std::function<int()>;

// Checks shared by the subcommands' options (run_options.cpp): a simulated time in (0, 1e6] s,
// a thread count of 0 (all cores) up to this machine's cores, a whole number in [lo, hi] (what
// it counts named). Each names the value it refuses and what it expects.
CLI::Validator simulatedTime();
CLI::Validator threadCount();
CLI::Validator wholeNumber(long long lo, long long hi, const std::string& what);

// Adds the subcommand to `cli`; when parsing chose it, `action` is set to what runs it.
void addBenchCommand(CLI::App& cli, Action& action);
void addRunCommand(CLI::App& cli, Action& action);
void addGuiCommand(CLI::App& cli, Action& action);
void addScenariosCommand(CLI::App& cli, Action& action);
void addValidateCommand(CLI::App& cli, Action& action);

}  // namespace qs::app
