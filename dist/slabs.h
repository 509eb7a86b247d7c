// How a run is cut among processes: slabs across one axis, each process (rank) owning the
// elements whose centres lie in its slab and holding copies ("ghosts") of the others' elements
// within a halo of it. Pure geometry, no messages: every rank computes the same slabs from the
// same state, and both sides of a message decide from the same position whether an element goes.
#pragma once

#include <vector>

#include "core/model.h"
#include "core/state.h"

namespace qs::dist {

struct Slabs {
  int axis = 0;                // the axis cut across (0, 1, 2: x, y, z)
  bool periodic = false;       // whether that axis is periodic (the last slab meets the first)
  double lo = 0.0, hi = 1.0;   // the domain's extent along it, m (the period on a periodic axis)
  std::vector<double> cut;     // ranks + 1 planes, cut[0] = lo, cut[ranks] = hi; slab r is
                               // [cut[r], cut[r + 1]); on a bounded axis the end slabs reach out
                               // to infinity

  int ranks() const { return static_cast<int>(cut.size()) - 1; }
  // The rank owning an element centred at coordinate c along the axis.
  int owner(double c) const;
  // Whether coordinate c lies within h of slab r (inside it counts), across the seam of a
  // periodic axis.
  bool within(double c, int r, double h) const;
};

// Slabs across the longest axis of the elements' extent (of the domain on a periodic axis) with
// equal element counts, each cut plane moved to the nearest face of the pore water's cells when
// the model has water (so a cell lies in one slab). A slab may be empty when cells are few.
Slabs cutSlabs(const core::Model& model, const core::State& state, int ranks);

// The halo every rank holds copies within: two of the largest radius and two skins. The
// candidate list reaches r_i + r_j + skin from an element, and each element moves at most half
// a skin before the list is rebuilt, so every candidate partner of an owned element, and every
// sphere overlapping an owned element's cells, is held, whether the slabs were cut at the
// list's build or between builds.
double haloWidth(const core::Model& model, const core::State& state);

}  // namespace qs::dist
