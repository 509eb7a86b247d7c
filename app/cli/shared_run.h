// `mpirun -np N quicksand run …`: the Simulation's steps shared among the ranks (app/sim's
// Stepper over dist::Subdomain). Every rank runs the procedure on the same whole state when it
// reads it; rank 0 alone writes the run's files and shows its progress. The grains are dealt
// again, in proportion to the ranks' measured speeds, when one rank is held up by a slower
// core (dist::Subdomain::load, checked every kBalanceSteps steps); the bits do not change.
#pragma once

#ifdef QS_WITH_MPI
#include <mpi.h>

#include <cstdint>
#include <memory>
#include <vector>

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
  std::int64_t cappedSolves() const override;

  // This rank's part, dealt from sim.state (whole) if no step has dealt it yet.
  const dist::Subdomain& part(Simulation& sim);

  // Steps between the checks of the ranks' balance, and the busiest rank's time over the
  // mean beyond which the grains are dealt again.
  static constexpr std::int64_t kBalanceSteps = 1000;
  static constexpr double kBalanceTolerance = 1.05;

 private:
  // Deals sim.state (whole) among the ranks in proportion to `speed` (empty: equal counts);
  // unless `always`, only if that moves a cut. Returns whether it dealt.
  bool dealBySpeed(Simulation& sim, const std::vector<double>& speed, bool always = false);

  MPI_Comm comm_;
  std::unique_ptr<dist::Subdomain> part_;
  std::int64_t steps_dealt_ = 0;  // steps since the part was dealt
  std::int64_t capped_before_ = 0;  // cappedSolves() of the parts before this one
};

}  // namespace qs::app
#endif
