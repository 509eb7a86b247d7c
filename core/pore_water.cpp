#include "core/pore_water.h"

namespace qs::core {

void computePoreVolumes(const Model&, State&, Workspace&) {}
void updatePorePressure(const Model&, State&, Workspace&) {}
void addFluidForces(const Model&, State&, Workspace&) {}

}  // namespace qs::core
