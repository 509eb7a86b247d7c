// One step of the coupled DEM / pore-water model, and `advance` for n of them. The window, the
// headless runner, the benchmarks and the tests all call these.
#pragma once

#include <cstdint>

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// Advances the state by model.dt. Reads the model, writes the state and the workspace.
void step(const Model& model, State& state, Workspace& ws);

// n steps.
void advance(const Model& model, State& state, Workspace& ws, std::int64_t n);

// Evaluates the forces of the current state without moving anything (used once when a run
// starts from a state whose forces were never computed, e.g. a freshly generated packing).
// Updates the tangential springs like a step's force stage does.
void evaluateForces(const Model& model, State& state, Workspace& ws);

}  // namespace qs::core
