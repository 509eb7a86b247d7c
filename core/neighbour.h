// Neighbour search: a cell list with cells at least one cut-off wide, and a Verlet list of
// candidate pairs within r_i + r_j + skin, rebuilt only when some particle has moved more than
// half the skin since the last build (then no pair can have closed the skin unseen). Inside it
// the pair pass keeps a near list of the candidates close to touching (Workspace::near_pair),
// filtered again when a particle has moved about half its gap (NearHalfGap).
#pragma once

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

// The two halves of needsRebuild, for loops that check the skin while passing over the particles
// for something else (the drift, integrate.h). Whether State::contacts holds a list for these
// particles:
inline bool hasCandidateList(const State& state) {
  return state.contacts.x_ref.size() == state.size() &&
         state.contacts.offset.size() == state.size() + 1;
}
// Whether a particle at x has moved more than half the skin from x_ref, where the list was built.
struct HalfSkin {
  PeriodicImage box;
  double limit2;  // (skin / 2)^2, m^2
  explicit HalfSkin(const Model& model)
      : box(model.domain), limit2(0.25 * model.skin * model.skin) {}
  bool exceeded(const Vec3& x, const Vec3& x_ref) const {
    return box.image(x - x_ref).squaredNorm() > limit2;
  }
};

// Whether a particle at x has moved more than half the near list's gap from x_near, where the
// list was filtered (Workspace::near_pair). The limit is 0.45 of the gap, not 0.5: rounding in
// the distances can then never let a pair left out reach contact unseen. A particle wrapped
// across a periodic seam since counts as having moved (the list is filtered again).
struct NearHalfGap {
  double limit2;  // (0.45 gap)^2, m^2
  explicit NearHalfGap(double gap) : limit2(0.2025 * gap * gap) {}
  bool exceeded(const Vec3& x, const Vec3& x_near) const {
    return (x - x_near).squaredNorm() > limit2;
  }
};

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
