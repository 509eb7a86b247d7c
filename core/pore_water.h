// Pore-water stages of the step (seed eqs. 1-3). Placeholder until the pore-water issue.
#pragma once

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

void computePoreVolumes(const Model& model, State& state, Workspace& ws);
void updatePorePressure(const Model& model, State& state, Workspace& ws);
void addFluidForces(const Model& model, State& state, Workspace& ws);

}  // namespace qs::core
