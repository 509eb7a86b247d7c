// One step of the coupled DEM / pore-water model, and `advance` for n of them. The window, the
// headless runner, the benchmarks and the tests all call these.
#pragma once

#include <cstdint>

#include "core/exchange.h"
#include "core/inputs.h"
#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// Advances the state by model.dt under the step's inputs (inputs.h: the loads the procedure sets
// before each step). Reads the model and the inputs, writes the state and the workspace. The
// passes over the elements are folded into one another (the drift packs the pair pass's records
// and checks the skin; the last force stage ends each element's step where it can; with water on
// two threads the pore-pressure stage runs beside the contacts): the same bits as stepByStage.
void step(const Model& model, const Inputs& inputs, State& state, Workspace& ws);
// The same for one process's part of a shared run.
void step(const Model& model, const Inputs& inputs, State& state, Workspace& ws,
          Exchange* exchange);
// The same with no inputs (a default Inputs: no prescribed loads).
void step(const Model& model, State& state, Workspace& ws);
// n steps.
void advance(const Model& model, State& state, Workspace& ws, std::int64_t n);

// The reference step: every stage a pass of its own, in step()'s order, nothing folded. It gives
// step()'s bits (tests/core/step_fusion_test.cpp holds them to it) and reads as the physics does:
// drift, neighbours, contacts, pore volumes, pore pressure, the water's forces, gravity and the
// boundary loads, the second half kick.
void stepByStage(const Model& model, const Inputs& inputs, State& state, Workspace& ws);

// Evaluates the forces of the current state without moving anything (used once when a run
// starts from a state whose forces were never computed, e.g. a freshly generated packing).
// Updates the tangential springs like a step's force stage does.
void evaluateForces(const Model& model, State& state, Workspace& ws, const Inputs& inputs = Inputs{},
                    Exchange* exchange = nullptr);

}  // namespace qs::core
