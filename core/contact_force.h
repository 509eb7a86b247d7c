// Contact forces (seed Fig. 2): for every candidate pair and every particle-wall pair, a linear
// normal spring + dashpot with no tension and an incremental tangential spring + dashpot capped
// by Coulomb friction. Writes State::force and State::torque (overwriting them) and updates the
// tangential springs in State::contacts and State::wall_spring.
#pragma once

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// Needs a valid candidate list (updateNeighbours) for the current positions.
void computeContactForces(const Model& model, State& state, Workspace& ws);

// The same, with a task that reads and writes nothing the contacts do run by the first thread
// before it joins the pair pass, whose blocks the other threads take meanwhile (on one thread:
// the task, then the contacts). For a serial stage: the cores stay busy while it runs.
using SideTask = void (*)(void* context);
void computeContactForces(const Model& model, State& state, Workspace& ws, SideTask side,
                          void* context);

}  // namespace qs::core
