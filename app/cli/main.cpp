// quicksand: the command line. Each subcommand lives in its own cli_*.cpp (command.h); this
// file wires them and maps failures to exit codes (error.h).
#include <exception>
#include <iostream>
#include <string>

#include "app/cli/command.h"
#include "app/sim/error.h"
#include "app/cli/version.h"
#ifdef QS_WITH_MPI
#include "dist/mpi_session.h"
#endif

int main(int argc, char** argv) {
  using namespace qs::app;
#ifdef QS_WITH_MPI
  // Under mpirun every rank runs this program; `run` and `bench` share their run among them.
  qs::dist::MpiSession mpi(argc, argv);
  if (qs::dist::worldSize() > 1 &&
      !(argc > 1 && (std::string(argv[1]) == "bench" || std::string(argv[1]) == "run"))) {
    if (qs::dist::worldRank() == 0) {
      std::cerr << "quicksand: " << (argc > 1 ? argv[1] : "(no subcommand)")
                << " runs in one process; under mpirun only `run` and `bench` are shared among "
                   "ranks\n";
    }
    return kExitBadInput;
  }
#endif
  CLI::App cli{"quicksand: 3-D DEM simulation of liquefaction in saturated sand, coupled to a "
               "cell-based pore-water model"};
  cli.set_version_flag("--version", std::string("quicksand ") + kVersion);
  cli.require_subcommand(1);
  Action action;
  addRunCommand(cli, action);
  addGuiCommand(cli, action);
  addBenchCommand(cli, action);
  addScenariosCommand(cli, action);
  addValidateCommand(cli, action);
  // A first word that is neither an option nor a subcommand is named (CLI11 would only say that
  // a subcommand is required).
  if (argc > 1 && argv[1][0] != '-' && cli.get_subcommands([&](const CLI::App* sub) {
                                         return sub->check_name(argv[1]);
                                       }).empty()) {
    std::string names;
    for (const CLI::App* sub : cli.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    std::cerr << "quicksand: unknown subcommand '" << argv[1] << "': expected one of " << names
              << " (quicksand --help)\n";
    return kExitBadInput;
  }
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = cli.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  // Under mpirun the ranks decide bad input and divergence alike (on the same scenario and the
  // same whole state): rank 0 says it for all. Anything else is said by the rank it befell.
  int rank = 0;
#ifdef QS_WITH_MPI
  rank = qs::dist::worldRank();
#endif
  const std::string who = rank == 0 ? "quicksand: " : "quicksand (rank " + std::to_string(rank) + "): ";
  try {
    return action ? action() : kExitOk;
  } catch (const InputError& e) {
    if (rank == 0) std::cerr << who << e.what() << "\n";
    return kExitBadInput;
  } catch (const DivergedError& e) {
    if (rank == 0) std::cerr << who << "diverged: " << e.what() << "\n";
    return kExitDiverged;
  } catch (const std::exception& e) {
    std::cerr << who << e.what() << "\n";
    return kExitFailure;
  }
}
