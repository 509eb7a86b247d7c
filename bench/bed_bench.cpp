#include "bench/bed_bench.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <stdexcept>
#include <vector>

#include "bench/lammps_data.h"
#include "core/contact_law.h"
#include "core/measure.h"
#include "core/parallel.h"
#include "core/particles.h"
#include "core/pore_water.h"
#include "core/step.h"
#ifdef QS_WITH_MPI
#include <mpi.h>

#include "dist/mpi_session.h"
#include "dist/subdomain.h"
#endif

namespace qs::app {

void setUpBed(const std::string& path, int threads, core::Model& model, core::State& state) {
  const LammpsData data = readLammpsData(path);
  model = core::Model{};
  model.domain.lo = data.lo;
  model.domain.hi = data.hi;
  model.domain.periodic = {true, true, false};
  model.gravity = core::Vec3(0.0, 0.0, -9.81);
  model.dt = 1.0e-5;
  model.skin = 0.4e-3;
  model.n_threads = threads;
  core::ContactLaw& law = model.contact;
  law.stiffness = core::StiffnessRule::kDirect;
  law.damping = core::DampingRule::kPerMass;
  law.kn = 634.0;
  law.kt = 2.0 / 7.0 * law.kn;
  law.damping_normal = 4605.0;
  law.damping_tangential = 0.5 * 4605.0;
  law.friction = 0.5;
  law.wall_friction = 0.5;
  core::Wall floor;
  floor.point = core::Vec3(0.0, 0.0, 0.0);
  floor.normal = core::Vec3::UnitZ();
  model.walls = {floor};
  state = core::State{};
  core::addPacking(state, data.packing);
  core::sortIntoSlabs(state, model.domain, 2.0 * data.packing.radius.front(), core::kOrderSlabs);
  core::prepareState(state, model.walls.size());
}

namespace {

// --fluid on: cells two mean diameters wide over the bed and one layer of water above it; real
// water (E_w = 2.2 GPa, K = 1e-4 m/s), implicit scheme, drained top face, the others closed.
void addBedWater(core::Model& model, core::State& state, core::Workspace& ws) {
  double d_sum = 0.0, z_top = model.domain.lo.z();
  for (std::size_t i = 0; i < state.size(); ++i) {
    d_sum += 2.0 * state.radius[i];
    z_top = std::max(z_top, state.x[i].z() + state.radius[i]);
  }
  const double width = 2.0 * d_sum / static_cast<double>(state.size());
  core::FluidModel& f = model.fluid;
  f.enabled = true;
  f.grid = core::coveringGrid(model.domain, width, z_top + width);
  f.bulk_modulus = 2.2e9;
  f.density = 1000.0;
  f.permeability = core::Vec3::Constant(1.0e-4);
  f.scheme = core::FluidModel::Scheme::kImplicit;
  f.faces[5].condition = core::FaceCondition::kDrained;
  core::initFluid(model, state, ws);
}

// The near list's way for --near (tuned, always, never).
core::Workspace::NearList nearListOf(const std::string& near) {
  return near == "always"  ? core::Workspace::NearList::kAlways
         : near == "never" ? core::Workspace::NearList::kNever
                           : core::Workspace::NearList::kTuned;
}

// The stage times of a timed run of run_s seconds, under a heading.
void printStageTimes(std::ostream& out, const char* heading,
                     const std::array<double, core::kStageCount>& seconds, double run_s) {
  out << heading << "\n";
  char buf[128];
  for (std::size_t s = 0; s < core::kStageCount; ++s) {
    if (seconds[s] == 0.0) continue;
    std::snprintf(buf, sizeof buf, "  %-14s %8.3f s  %5.1f %%\n",
                  std::string(core::kStageNames[s]).c_str(), seconds[s], 100.0 * seconds[s] / run_s);
    out << buf;
  }
}

// Timed steps in chunks of 100 of two ways (two runs, or one run two ways), alternately, the
// order swapped every round: the machine's swings hit both alike. advance(way, n) steps way
// `way` n steps. Per way, the seconds and the steps.
struct Alternated {
  std::array<double, 2> seconds{};
  std::array<std::int64_t, 2> steps{};
  double total() const { return seconds[0] + seconds[1]; }
  double rate(int way, double n) const { return n * steps[way] / seconds[way]; }
};
template <class Advance>
Alternated alternate(std::int64_t steps, Advance&& advance) {
  using Clock = std::chrono::steady_clock;
  Alternated a;
  for (std::int64_t k = 0, round = 0; k < steps; ++round) {
    for (int w = 0; w < 2 && k < steps; ++w) {
      const int way = static_cast<int>((round + w) % 2);
      const std::int64_t chunk = std::min<std::int64_t>(100, steps - k);
      const auto c0 = Clock::now();
      advance(way, chunk);
      a.seconds[way] += std::chrono::duration<double>(Clock::now() - c0).count();
      a.steps[way] += chunk;
      k += chunk;
    }
  }
  return a;
}

std::string fluidComparedLine(const Alternated& a, double n) {
  char buf[192];
  std::snprintf(buf, sizeof buf,
                "water compared: dry %.4g, with water %.4g particle-steps/s (with water/dry "
                "%.3f)\n",
                a.rate(0, n), a.rate(1, n), a.rate(1, n) / a.rate(0, n));
  return buf;
}

#ifdef QS_WITH_MPI
// Each rank's stage times (a column a rank, up to kRankColumns; beyond, the least and the
// greatest over the ranks), from seconds[r kStageCount + s]: where one rank computes while the
// others wait (the wait is in their exchange).
void printRankStageTimes(std::ostream& out, const std::vector<double>& seconds, int ranks,
                         double run_s) {
  constexpr int kRankColumns = 8;
  const bool columns = ranks <= kRankColumns;
  char buf[64];
  std::snprintf(buf, sizeof buf, "stage times (s, %.3f s timed):\n  %-14s", run_s, "");
  out << buf;
  for (int r = 0; r < (columns ? ranks : 2); ++r) {
    const std::string head = columns ? "rank " + std::to_string(r) : (r ? "most" : "least");
    std::snprintf(buf, sizeof buf, " %9s", head.c_str());
    out << buf;
  }
  out << "\n";
  for (std::size_t s = 0; s < core::kStageCount; ++s) {
    double lo = seconds[s], hi = seconds[s];
    for (int r = 1; r < ranks; ++r) {
      lo = std::min(lo, seconds[r * core::kStageCount + s]);
      hi = std::max(hi, seconds[r * core::kStageCount + s]);
    }
    if (hi == 0.0) continue;
    std::snprintf(buf, sizeof buf, "  %-14s", std::string(core::kStageNames[s]).c_str());
    out << buf;
    for (int r = 0; r < (columns ? ranks : 2); ++r) {
      const double v = columns ? seconds[r * core::kStageCount + s] : (r ? hi : lo);
      std::snprintf(buf, sizeof buf, " %9.3f", v);
      out << buf;
    }
    out << "\n";
  }
}

// The bench under mpirun: the bed cut into one slab per rank (dist/subdomain.h), each rank on
// its --threads. Rank 0 prints; the rate is the slowest rank's (every step waits for it), the
// hash the whole state's, which is the one process's for the same steps.
int runSharedBedBench(const BedBenchOptions& opt, core::Model& model, core::State& state,
                      core::Workspace& ws, std::ostream& out) {
  if (opt.near == "compare") throw std::invalid_argument("bench --near compare runs on one rank");
  const int rank = dist::worldRank(), ranks = dist::worldSize();
  // With --fluid compare, the dry bed beside the wet one (which the figures below are of).
  std::unique_ptr<dist::Subdomain> dry;
  const core::Model dry_model = model;
  if (opt.fluid_compare) {
    dry = std::make_unique<dist::Subdomain>(MPI_COMM_WORLD, model, state);
    dry->workspace().near_list = nearListOf(opt.near);
  }
  if (opt.fluid) addBedWater(model, state, ws);
  auto wet = std::make_unique<dist::Subdomain>(MPI_COMM_WORLD, model, state);
  wet->workspace().near_list = nearListOf(opt.near);
  // After the warm-up the bricks are cut again for the ranks' speeds over it (as `run` cuts
  // them, app/cli/shared_run.cpp): a rank on a slower core gets fewer grains. The bits do not
  // depend on the cut.
  std::vector<std::string> recut;
  const auto rebalance = [&](std::unique_ptr<dist::Subdomain>& part, const core::Model& m,
                             const char* what) {
    const dist::Subdomain::Load load = part->load();
    if (load.speed.empty() || !opt.balance) return;
    core::State whole;
    core::Workspace measures;
    part->gatherAll(m, whole, measures);
    const dist::Bricks bricks = dist::cutBricks(m, whole, ranks, load.speed);
    part = std::make_unique<dist::Subdomain>(MPI_COMM_WORLD, m, whole, &bricks);
    part->workspace().near_list = nearListOf(opt.near);
    char line[160];
    std::snprintf(line, sizeof line,
                  "%s: bricks cut again for the ranks' speeds (the busiest rank %.3f x the "
                  "mean over the warm-up)\n",
                  what, load.imbalance);
    recut.push_back(line);
  };
  char buf[256];
  const std::size_t n = wet->total();
  if (rank == 0) {
    std::snprintf(buf, sizeof buf,
                  "bed %s: %zu spheres, dt %.3g s, %d ranks x %d threads, bricks %s\n",
                  opt.bed.c_str(), n, model.dt, ranks, core::threadCount(model),
                  wet->bricks().shape().c_str());
    out << buf;
  }
  using Clock = std::chrono::steady_clock;
  wet->evaluateForces();
  wet->advance(opt.warmup);
  rebalance(wet, model, opt.fluid ? "with water" : "dry");
  if (dry) {
    dry->evaluateForces();
    dry->advance(opt.warmup);
    rebalance(dry, dry_model, "dry");
  }
  dist::Subdomain& sub = *wet;
  if (rank == 0) {
    for (const std::string& line : recut) out << line;
  }
  sub.workspace().stage_seconds.fill(0.0);
  const auto rebuilds0 = sub.workspace().n_rebuilds;
  const auto bytes0 = sub.bytesSent();
  std::int64_t wet_steps = opt.steps;
  double run_s = 0.0;
  if (dry) {
    const Alternated a = alternate(opt.steps, [&](int way, std::int64_t k) {
      MPI_Barrier(MPI_COMM_WORLD);
      (way == 1 ? sub : *dry).advance(k);
      MPI_Barrier(MPI_COMM_WORLD);
    });
    if (rank == 0) out << fluidComparedLine(a, static_cast<double>(n));
    wet_steps = a.steps[1];
    run_s = a.seconds[1];
  } else {
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = Clock::now();
    sub.advance(opt.steps);
    MPI_Barrier(MPI_COMM_WORLD);
    run_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  // Per rank: owned, ghosts, bytes sent per step.
  const double mine[3] = {static_cast<double>(sub.owned()), static_cast<double>(sub.ghosts()),
                          static_cast<double>(sub.bytesSent() - bytes0) / wet_steps};
  std::vector<double> all(3 * static_cast<std::size_t>(ranks));
  MPI_Gather(mine, 3, MPI_DOUBLE, all.data(), 3, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  std::vector<double> stages(core::kStageCount * static_cast<std::size_t>(ranks));
  MPI_Gather(sub.workspace().stage_seconds.data(), core::kStageCount, MPI_DOUBLE, stages.data(),
             core::kStageCount, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  const std::uint64_t hash = sub.hash();
  const core::State whole = sub.gather();
  if (rank != 0) return 0;
  std::snprintf(buf, sizeof buf, "steps: %lld in %.3f s\nparticle-steps/s: %.4g\n",
                static_cast<long long>(wet_steps), run_s,
                static_cast<double>(n) * wet_steps / run_s);
  out << buf;
  std::snprintf(buf, sizeof buf, "neighbour rebuilds: %lld\n",
                static_cast<long long>(sub.workspace().n_rebuilds - rebuilds0));
  out << buf;
  for (int r = 0; r < ranks; ++r) {
    std::snprintf(buf, sizeof buf, "  rank %d: %.0f owned, %.0f ghosts, %.4g bytes sent/step\n", r,
                  all[3 * r], all[3 * r + 1], all[3 * r + 2]);
    out << buf;
  }
  std::snprintf(buf, sizeof buf, "kinetic energy: %.4g J\n", core::kineticEnergy(whole));
  out << buf;
  std::snprintf(buf, sizeof buf, "state hash: 0x%016llx\n", static_cast<unsigned long long>(hash));
  out << buf;
  if (opt.fluid) {
    const core::CellGrid& g = model.fluid.grid;
    std::snprintf(buf, sizeof buf,
                  "water: %d x %d x %d cells of %.3g mm, balance error %.3g m^3 of %.3g m^3\n",
                  g.n.x(), g.n.y(), g.n.z(), 1e3 * g.width.x(),
                  core::waterBalanceError(whole.fluid), core::totalWaterVolume(whole.fluid));
    out << buf;
  }
  printRankStageTimes(out, stages, ranks, run_s);
  return 0;
}
#endif

}  // namespace

int runBedBench(const BedBenchOptions& opt, std::ostream& out) {
  core::Model model;
  core::State state;
  setUpBed(opt.bed, opt.threads, model, state);
#ifdef QS_WITH_MPI
  if (dist::worldSize() > 1 || dist::launchedByMpirun()) {
    core::Workspace ws;
    return runSharedBedBench(opt, model, state, ws, out);
  }
#endif
  // With --fluid compare, the dry bed beside the wet one (which the figures below are of).
  core::Model dry_model;
  core::State dry_state;
  core::Workspace dry_ws;
  if (opt.fluid_compare) dry_model = model, dry_state = state;
  core::Workspace ws;
  if (opt.fluid) addBedWater(model, state, ws);
  const double dt_limit = core::stableTimeStep(model.contact, state.radius, state.mass);
  char buf[256];
  std::snprintf(buf, sizeof buf, "bed %s: %zu spheres, dt %.3g s (stable limit %.3g s), %d threads\n",
                opt.bed.c_str(), state.size(), model.dt, dt_limit, core::threadCount(model));
  out << buf;

  using Clock = std::chrono::steady_clock;
  core::evaluateForces(model, state, ws);
  auto t0 = Clock::now();
  core::advance(model, state, ws, opt.warmup);
  if (opt.fluid_compare) {
    core::evaluateForces(dry_model, dry_state, dry_ws);
    core::advance(dry_model, dry_state, dry_ws, opt.warmup);
  }
  const double warm_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::snprintf(buf, sizeof buf, "warm-up: %lld steps in %.3f s (untimed)\n",
                static_cast<long long>(opt.warmup), warm_s);
  out << buf;

  ws.stage_seconds.fill(0.0);
  const auto rebuilds0 = ws.n_rebuilds;
  const auto near0 = ws.n_near_passes;
  double run_s = 0.0;
  std::int64_t timed = opt.steps;  // of the run the figures below are of
  if (opt.near == "compare") {
    // Without and with the near list, alternately (both ways give the same bits).
    const Alternated a = alternate(opt.steps, [&](int with, std::int64_t k) {
      ws.near_list = with ? core::Workspace::NearList::kAlways : core::Workspace::NearList::kNever;
      core::advance(model, state, ws, k);
    });
    run_s = a.total();
    const double n = static_cast<double>(state.size());
    std::snprintf(buf, sizeof buf,
                  "near list compared: without %.4g, with %.4g particle-steps/s (with/without "
                  "%.3f)\n",
                  a.rate(0, n), a.rate(1, n), a.rate(1, n) / a.rate(0, n));
    out << buf;
  } else if (opt.fluid_compare) {
    ws.near_list = dry_ws.near_list = nearListOf(opt.near);
    const Alternated a = alternate(opt.steps, [&](int wet, std::int64_t k) {
      if (wet) {
        core::advance(model, state, ws, k);
      } else {
        core::advance(dry_model, dry_state, dry_ws, k);
      }
    });
    out << fluidComparedLine(a, static_cast<double>(state.size()));
    run_s = a.seconds[1];
    timed = a.steps[1];
  } else {
    ws.near_list = nearListOf(opt.near);
    t0 = Clock::now();
    core::advance(model, state, ws, opt.steps);
    run_s = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const double rate = static_cast<double>(state.size()) * timed / run_s;
  std::snprintf(buf, sizeof buf, "steps: %lld in %.3f s\nparticle-steps/s: %.4g\n",
                static_cast<long long>(timed), run_s, rate);
  out << buf;
  std::snprintf(buf, sizeof buf, "coordination: %.3f\nneighbour rebuilds: %lld\n",
                core::coordinationNumber(state, ws),
                static_cast<long long>(ws.n_rebuilds - rebuilds0));
  out << buf;
  const std::string kept = opt.near != "tuned"                  ? ""
                           : ws.near_tuner.keepsNearList() ? " (the tuner keeps it)"
                                                             : " (the tuner drops it)";
  std::snprintf(buf, sizeof buf, "near list: %.1f %% of pair passes%s, gap %.3g mm\n",
                100.0 * static_cast<double>(ws.n_near_passes - near0) /
                    static_cast<double>(timed),
                kept.c_str(), 1e3 * ws.near_gap);
  out << buf;
  std::snprintf(buf, sizeof buf, "kinetic energy: %.4g J\n", core::kineticEnergy(state));
  out << buf;
  // The same hash for the same bed, steps and build whatever the thread count: a change meant to
  // keep the bits can be checked against the last build's figure.
  std::snprintf(buf, sizeof buf, "state hash: 0x%016llx\n",
                static_cast<unsigned long long>(core::stateHash(state)));
  out << buf;
  if (opt.fluid) {
    const core::CellGrid& g = model.fluid.grid;
    std::snprintf(buf, sizeof buf,
                  "water: %d x %d x %d cells of %.3g mm, %.1f CG iterations/step, "
                  "balance error %.3g m^3 of %.3g m^3\n",
                  g.n.x(), g.n.y(), g.n.z(), 1e3 * g.width.x(),
                  static_cast<double>(ws.fluid.total_iterations) / (opt.warmup + timed),
                  core::waterBalanceError(state.fluid), core::totalWaterVolume(state.fluid));
    out << buf;
  }
  printStageTimes(out, "stage times:", ws.stage_seconds, run_s);
  return 0;
}

}  // namespace qs::app
