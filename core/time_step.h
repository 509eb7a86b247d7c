// Validation of the requested time step against the stable limit of the packing
// (stableTimeStep in contact_law.h): a run with a step above the limit is refused, not started.
#pragma once

#include "core/model.h"
#include "core/state.h"

namespace qs::core {

// Throws std::invalid_argument when model.dt is not positive and finite, or exceeds
// stableTimeStep(model.contact, state.radius, state.mass); the message gives both steps (s).
// Reads only; an empty state has no limit.
void checkTimeStep(const Model& model, const State& state);

}  // namespace qs::core
