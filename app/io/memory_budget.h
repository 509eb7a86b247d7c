// What a scenario will hold in memory, estimated before anything is allocated, so that a run
// the machine cannot hold is refused at once instead of growing until the allocator fails.
#pragma once

#include <cstdint>

#include "app/sim/scenario.h"

namespace qs::app {

// Bytes the run is expected to need at most: a fixed part plus, per element, its arrays, its
// contact springs and neighbour lists in a dense packing, and per water cell its arrays.
std::uint64_t estimatedBytes(const Scenario& s);
// The memory this process may still use: the lesser of the kernel's MemAvailable and the
// cgroup's limit less its use, bytes (0 if neither can be read).
std::uint64_t availableBytes();
// Throws InputError naming specimen.lattice (and water.cells) with the estimate and what the
// machine has when the estimate does not fit.
void checkMemoryFits(const Scenario& s);

}  // namespace qs::app
