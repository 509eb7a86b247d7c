// Velocity-Verlet integration (kick-drift-kick) of translation and rotation. Exact for constant
// acceleration, second order otherwise; forces of the previous evaluation live in State so a
// resumed run continues bit for bit. Elements of a fixed type (the base plate) do not move.
#pragma once

#include "core/model.h"
#include "core/state.h"

namespace qs::core {

// v += dt/2 * F/m, w += dt/2 * T/I; x += dt * v (wrapped into the periodic box); time += dt.
void kickDrift(const Model& model, State& state);

// v += dt/2 * F/m, w += dt/2 * T/I with this step's forces; step += 1.
void kick(const Model& model, State& state);

// Adds gravity (scaled per element type) to State::force.
void addGravity(const Model& model, State& state);

}  // namespace qs::core
