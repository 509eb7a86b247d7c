#include "app/cli/shared_run.h"

#ifdef QS_WITH_MPI
#include <iostream>

#include "core/boundary.h"

namespace qs::app {

namespace {

bool sameCuts(const dist::Bricks& a, const dist::Bricks& b) {
  for (int k = 0; k < 3; ++k) {
    if (a.axis[k].cut != b.axis[k].cut) return false;
  }
  return true;
}

}  // namespace

void SharedRun::step(Simulation& sim) {
  // A rank on a slower core (a busy machine, a core its host shares) holds every other up at
  // each step's messages; its share is cut down to match, as threads share their blocks.
  // (Before a step, not after: what is measured after it reads the last force evaluation,
  // which a part dealt anew has not made.)
  if (steps_dealt_ > 0 && steps_dealt_ % kBalanceSteps == 0 && part_->ranks() > 1) {
    const dist::Subdomain::Load load = part_->load();
    if (!load.speed.empty() && load.imbalance > kBalanceTolerance) {
      part_->gatherAll(sim.model, sim.state, sim.ws);
      // (Cuts with water lie on cell faces: a share finer than a layer of cells moves none.)
      if (dealBySpeed(sim, load.speed) && part_->rank() == 0) {
        std::cerr << "\n  the grains dealt again for the ranks' speeds (the busiest rank took "
                  << load.imbalance << " x the mean)\n";
      }
    }
  }
  part_->step(sim.inputs);
  ++steps_dealt_;
  sim.state.time = part_->local().time;
  sim.state.step = part_->local().step;
}

void SharedRun::gather(Simulation& sim) { part_->gatherAll(sim.model, sim.state, sim.ws); }

void SharedRun::deal(Simulation& sim) {
  // (A new phase's model: the speeds of the last part's, the cores being the same.)
  dealBySpeed(sim, part_ == nullptr ? std::vector<double>{} : part_->load().speed, true);
}

bool SharedRun::dealBySpeed(Simulation& sim, const std::vector<double>& speed, bool always) {
  const bool first = part_ == nullptr;
  int size = 1;
  MPI_Comm_size(comm_, &size);
  const dist::Bricks bricks = dist::cutBricks(sim.model, sim.state, size, speed);
  if (!always && !first && sameCuts(bricks, part_->bricks())) return false;
  capped_before_ = cappedSolves();  // (the new part's workspace counts from zero)
  part_ = std::make_unique<dist::Subdomain>(comm_, sim.model, sim.state, &bricks);
  steps_dealt_ = 0;
  sim.dealt_version = sim.model_version;
  if (first && part_->rank() == 0) {
    std::cerr << "  the grains dealt to " << part_->ranks() << " ranks in bricks "
              << part_->bricks().shape() << "\n";
  }
  return true;
}

const dist::Subdomain& SharedRun::part(Simulation& sim) {
  if (part_ == nullptr || sim.dealt_version != sim.model_version) {
    wholeState(sim);
    deal(sim);
  }
  return *part_;
}

std::int64_t SharedRun::cappedSolves() const {
  // (Every rank's solve stops alike: its sums are every rank's.)
  return capped_before_ + (part_ == nullptr ? 0 : part_->workspace().fluid.capped_steps);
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
