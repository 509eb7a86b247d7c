// The packed-specimen cache: a test scenario starts from the specimen its packing made, packed
// once and kept in Scenario::cache_dir under a name made from what shapes the packing.
#pragma once

#include <string>

#include "app/sim/scenario.h"
#include "app/sim/simulation.h"

namespace qs::app {

// The cache file of a scenario's packed specimen: a hash of the fields that shape the packing
// ([specimen] but cache_dir, [contact] but friction, [packing], time.dt, water.cells,
// water.density), the specimen file format, the engine's source hash and the particle order
// the packing starts from, so a cached packing is reused only by the engine that packed it,
// from the same start.
std::string specimenCacheFile(const Scenario& scenario);

// makeSimulation, from the cached packed specimen when the scenario is a test and its cache
// file exists (logged), else from the start.
Simulation openSimulation(const Scenario& scenario);

// Writes the packed specimen a simulation has just made (Simulation::packed_pending) to the
// cache (write then rename), and logs it. Nothing when none is pending.
void cachePackedSpecimen(Simulation& sim);

}  // namespace qs::app
