// quicksand: the command line. Each subcommand is wired here; the work lives in app/ and core/.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "app/bench.h"
#include "app/error.h"
#include "app/version.h"

int main(int argc, char** argv) {
  using namespace qs::app;
  CLI::App cli{"quicksand: 3-D DEM simulation of liquefaction in saturated sand, coupled to a "
               "cell-based pore-water model"};
  cli.set_version_flag("--version", std::string("quicksand ") + kVersion);
  cli.require_subcommand(1);

  BedBenchOptions bench;
  CLI::App* cmd_bench = cli.add_subcommand(
      "bench", "measure the step's throughput on a settled bed (LAMMPS data file)");
  cmd_bench->add_option("--bed", bench.bed, "LAMMPS/LIGGGHTS data file of the bed")
      ->required()
      ->check(CLI::ExistingFile);
  cmd_bench->add_option("--threads", bench.threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd_bench->add_option("--steps", bench.steps, "timed steps")->check(CLI::PositiveNumber);
  cmd_bench->add_option("--warmup", bench.warmup, "untimed steps before timing")
      ->check(CLI::NonNegativeNumber);

  CLI::App* cmd_run = cli.add_subcommand("run", "run a scenario (not built yet)");
  CLI::App* cmd_gui = cli.add_subcommand("gui", "open the live window (not built yet)");
  CLI::App* cmd_scen = cli.add_subcommand("scenarios", "list the built-in scenarios (not built yet)");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }

  try {
    if (cmd_bench->parsed()) return runBedBench(bench, std::cout);
    for (CLI::App* c : {cmd_run, cmd_gui, cmd_scen}) {
      if (c->parsed()) {
        std::cerr << "quicksand " << c->get_name() << ": not built yet in this version\n";
        return kExitFailure;
      }
    }
  } catch (const InputError& e) {
    std::cerr << "quicksand: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const DivergedError& e) {
    std::cerr << "quicksand: diverged: " << e.what() << "\n";
    return kExitDiverged;
  } catch (const std::exception& e) {
    std::cerr << "quicksand: " << e.what() << "\n";
    return kExitFailure;
  }
  return kExitOk;
}
