// Neighbour search: a cell list with cells at least one cut-off wide, and a Verlet list of
// candidate pairs within r_i + r_j + skin, rebuilt only when some particle has moved more than
// half the skin since the last build (then no pair can have closed the skin unseen).
#pragma once

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// True when the candidate list must be rebuilt before forces are evaluated: there is none for
// these particles, or one has moved more than half the skin from where the list was built.
bool needsRebuild(const Model& model, const State& state);

// Rebuilds the candidate list in State::contacts, carrying each surviving pair's spring over,
// and the reverse index and per-pair buffers in the workspace. Throws std::invalid_argument if a
// periodic axis is shorter than two cut-offs (minimum image would be ambiguous).
void rebuildNeighbours(const Model& model, State& state, Workspace& ws);

// The workspace's reverse index and per-pair buffers for the list in State::contacts (part of
// rebuildNeighbours; alone, for a list the state brought to a fresh workspace).
void indexPairs(const State& state, Workspace& ws);

// needsRebuild, then rebuildNeighbours when it says so (or indexPairs, for a fresh workspace).
void updateNeighbours(const Model& model, State& state, Workspace& ws);

}  // namespace qs::core
