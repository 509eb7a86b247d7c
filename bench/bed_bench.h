// `quicksand bench`: throughput of the step on a settled bed, with the contact law all peer
// codes were given (bench/beds/README.md).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "core/model.h"
#include "core/state.h"

namespace qs::app {

struct BedBenchOptions {
  std::string bed;            // LAMMPS data file
  int threads = 0;            // 0 = all cores
  std::int64_t steps = 5000;  // timed steps
  std::int64_t warmup = 1000; // untimed steps first
  bool fluid = false;         // add the pore-water stages
  // The bed dry and with water side by side (two copies, on the same ranks and threads), the
  // timed steps in chunks of 100, alternately of each: the coupled step against the DEM step.
  bool fluid_compare = false;
  // The pair pass's near list (core/workspace.h): "tuned" (as step() runs it), "always",
  // "never", or "compare": the timed steps in chunks of 100, alternately without and with it.
  std::string near = "tuned";
  // Under mpirun: cut the bricks again after the warm-up for the ranks' speeds over it, as a
  // run does (dist::Subdomain::load); off: the cut of equal grain counts throughout.
  bool balance = true;
};

// The peers' benchmark set-up for a bed: kn = 634 N/m, gamma_n = 4605 1/s, kt = 2/7 kn,
// gamma_t = gamma_n/2, mu = 0.5, dt = 1e-5 s, skin 0.4 mm, gravity, periodic x and y,
// a frictional wall at z = 0. Fills model and state (particles sorted spatially).
void setUpBed(const std::string& path, int threads, core::Model& model, core::State& state);

// Runs the benchmark and prints warm-up, particle-steps/s, coordination and the stage times.
int runBedBench(const BedBenchOptions& opt, std::ostream& out);

}  // namespace qs::app
