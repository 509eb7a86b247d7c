// `mpirun -np N quicksand run …`: the Simulation's steps shared among the ranks (app/sim's
// Stepper over dist::Subdomain). Every rank runs the procedure on the same whole state when it
// reads it; rank 0 alone writes the run's files and shows its progress.
#pragma once

#ifdef QS_WITH_MPI
#include <mpi.h>

#include <memory>

#include "app/sim/simulation.h"
#include "dist/subdomain.h"

namespace qs::app {

class SharedRun final : public Stepper {
 public:
  explicit SharedRun(MPI_Comm comm) : comm_(comm) {}

  void step(Simulation& sim) override;
  void gather(Simulation& sim) override;
  void deal(Simulation& sim) override;
  bool anyJoinsSides(double y_low, double y_high) override;

  // This rank's part, dealt from sim.state (whole) if no step has dealt it yet.
  const dist::Subdomain& part(Simulation& sim);

 private:
  MPI_Comm comm_;
  std::unique_ptr<dist::Subdomain> part_;
};

}  // namespace qs::app
#endif
