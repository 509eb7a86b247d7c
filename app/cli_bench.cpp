#include <iostream>
#include <memory>

#include "app/bench.h"
#include "app/command.h"

namespace qs::app {

void addBenchCommand(CLI::App& cli, Action& action) {
  auto opt = std::make_shared<BedBenchOptions>();
  CLI::App* cmd = cli.add_subcommand(
      "bench", "measure the step's throughput on a settled bed (LAMMPS data file)");
  cmd->add_option("--bed", opt->bed, "LAMMPS/LIGGGHTS data file of the bed")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--threads", opt->threads, "worker threads (0: all cores)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--steps", opt->steps, "timed steps")->check(CLI::PositiveNumber);
  cmd->add_option("--warmup", opt->warmup, "untimed steps before timing")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([opt, &action] { action = [opt] { return runBedBench(*opt, std::cout); }; });
}

}  // namespace qs::app
