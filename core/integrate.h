// Velocity-Verlet integration (kick-drift-kick) of translation and rotation. Exact for constant
// acceleration, second order otherwise; forces of the previous evaluation live in State so a
// resumed run continues bit for bit. Elements of a fixed type (the base plate) do not move.
#pragma once

#include "core/exchange.h"
#include "core/inputs.h"
#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// The inputs (inputs.h) give the plate's prescribed velocity and weight; a default Inputs none.

// v += dt/2 * F/m, w += dt/2 * T/I; x += dt * v (wrapped into the periodic box); time += dt.
void kickDrift(const Model& model, State& state, const Inputs& inputs = Inputs{});
// kickDrift, and in the same pass over the elements what the force stages would read them again
// for: the pair pass's partner records (Workspace::packed_*) and whether any element has moved
// half the skin since the candidate list was built (StepHandOff::skin_exceeded, as needsRebuild).
// With an exchange, the rigid plate's sums are every process's (Exchange::plateSums).
void kickDrift(const Model& model, const Inputs& inputs, State& state, Workspace& ws,
               Exchange* exchange = nullptr);

// v += dt/2 * F/m, w += dt/2 * T/I with this step's forces; step += 1.
void kick(const Model& model, State& state, const Inputs& inputs = Inputs{},
          Exchange* exchange = nullptr);

// The rigid loading plate's momentum (kg m/s), force (N) and mass (kg): sums over its elements
// in element order.
void plateSums(const State& state, Vec3& momentum, Vec3& force, double& mass);

// Adds gravity (scaled per element type) to State::force.
void addGravity(const Model& model, State& state, const Inputs& inputs = Inputs{});

// Whether step() may end each element's step in the last force stage's pass over the elements
// (finishElements) instead of in passes of their own: no boundary loads (they come after
// gravity) and no rigid plate (its kick needs every plate element's force first).
bool canFinishElementwise(const Model& model);
// addGravity and kick (but not step += 1) for elements [begin, end), whose other forces are
// complete: the same operations in the same order, so the same bits.
void finishElements(const Model& model, const Inputs& inputs, State& state, std::size_t begin,
                    std::size_t end);

}  // namespace qs::core
