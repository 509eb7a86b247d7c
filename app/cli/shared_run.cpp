#include "app/cli/shared_run.h"

#ifdef QS_WITH_MPI
#include <iostream>

#include "core/boundary.h"

namespace qs::app {

void SharedRun::step(Simulation& sim) {
  part_->step(sim.inputs);
  sim.state.time = part_->local().time;
  sim.state.step = part_->local().step;
}

void SharedRun::gather(Simulation& sim) { part_->gatherAll(sim.model, sim.state, sim.ws); }

void SharedRun::deal(Simulation& sim) {
  const bool first = part_ == nullptr;
  part_ = std::make_unique<dist::Subdomain>(comm_, sim.model, sim.state);
  sim.dealt_version = sim.model_version;
  if (first && part_->rank() == 0) {
    std::cerr << "  the grains dealt to " << part_->ranks() << " ranks in bricks "
              << part_->bricks().shape() << "\n";
  }
}

const dist::Subdomain& SharedRun::part(Simulation& sim) {
  if (part_ == nullptr || sim.dealt_version != sim.model_version) {
    wholeState(sim);
    deal(sim);
  }
  return *part_;
}

bool SharedRun::anyJoinsSides(double y_low, double y_high) {
  const core::State& st = part_->local();
  int any = 0;
  for (std::size_t i = 0; i < st.size() && !any; ++i) {
    if (!part_->isOwned(i) || st.type[i] != core::ElementType::kInterior) continue;
    any = st.x[i].y() < y_low || st.x[i].y() > y_high ? 1 : 0;
  }
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, comm_);
  return any != 0;
}

}  // namespace qs::app
#endif
