// How a run is cut among processes: bricks, a grid of cuts on each axis (one axis cut alone:
// slabs). Each process (rank) owns the elements whose centres lie in its brick and holds copies
// ("ghosts") of the others' elements within a halo of it. Pure geometry, no messages: every rank
// computes the same bricks from the same state, and both sides of a message decide from the same
// position whether an element goes.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/model.h"
#include "core/state.h"

namespace qs::dist {

// The cuts across one axis.
struct AxisCuts {
  bool periodic = false;       // the last part meets the first across the seam
  double lo = 0.0, hi = 1.0;   // the domain's extent along the axis, m (the period if periodic)
  std::vector<double> cut = {0.0, 1.0};  // parts + 1 planes, cut[0] = lo, cut[parts] = hi; part k
                                         // is [cut[k], cut[k + 1]); on a bounded axis the end
                                         // parts reach out to infinity

  int parts() const { return static_cast<int>(cut.size()) - 1; }
  int owner(double c) const;               // the part holding coordinate c
  bool within(double c, int k, double h) const;  // c within h of part k (inside counts)
  // Calls f(k) for each part coordinate c is within h of: a run of neighbouring parts about its
  // owner's (parts are intervals), across the seam of a periodic axis.
  template <class F>
  void forEachHolder(double c, double h, F&& f) const {
    const int n = parts(), o = owner(c);
    f(o);
    int down = 0;
    for (int k = 1; k < n; ++k) {
      const int d = o - k;
      if (d < 0 && !periodic) break;
      const int r = (d % n + n) % n;
      if (!within(c, r, h)) break;
      f(r);
      down = k;
    }
    for (int k = 1; k < n - down; ++k) {
      const int d = o + k;
      if (d >= n && !periodic) break;
      const int r = d % n;
      if (!within(c, r, h)) break;
      f(r);
    }
  }
};

struct Bricks {
  std::array<AxisCuts, 3> axis;  // per axis x, y, z; rank = i + n_x (j + n_y k) for brick (i, j, k)

  int ranks() const { return axis[0].parts() * axis[1].parts() * axis[2].parts(); }
  int rankOf(int i, int j, int k) const { return i + axis[0].parts() * (j + axis[1].parts() * k); }
  // The rank owning an element centred at x.
  int owner(const core::Vec3& x) const {
    return rankOf(axis[0].owner(x[0]), axis[1].owner(x[1]), axis[2].owner(x[2]));
  }
  // Whether x lies within h of brick r along every axis (a box about the brick).
  bool within(const core::Vec3& x, int r, double h) const;
  // Calls f(r) for every rank x is within h of.
  template <class F>
  void forEachHolder(const core::Vec3& x, double h, F&& f) const {
    axis[2].forEachHolder(x[2], h, [&](int k) {
      axis[1].forEachHolder(x[1], h, [&](int j) {
        axis[0].forEachHolder(x[0], h, [&](int i) { f(rankOf(i, j, k)); });
      });
    });
  }
  // "4 x 1 x 1": the parts per axis.
  std::string shape() const;
};

// Bricks of equal element counts per axis for `ranks` ranks: the grid of parts whose cut planes
// have the least area across the elements' extent (the domain's on a periodic axis) among those
// whose parts are at least two halos thick, slabs on a tie (with water, first among those with
// at least a tile of the pressure solve's cells, core::kTileEdge, a part along each axis cut);
// each plane moved to the nearest cell face when the model has water (so a cell lies in one
// brick; a tile may not: the rank holding its middle cell solves it), not onto a bounded axis's
// end faces (the end cells reach out to infinity, and the end bricks own what lies beyond the
// grid). A brick may be empty when cells are few.
// With `speed` (per rank, elements a second: Subdomain::load), the parts along each axis
// hold shares of the elements in proportion to the summed speed of their ranks instead of equal
// counts, so a rank on a slower core gets fewer (exactly so for slabs; for bricks per axis).
Bricks cutBricks(const core::Model& model, const core::State& state, int ranks,
                 const std::vector<double>& speed = {});
// Slabs: `parts` across one axis, the others whole (cut as cutBricks cuts an axis).
Bricks cutSlabs(const core::Model& model, const core::State& state, int axis, int parts);
// The same with parts (n_x, n_y, n_z) (and `speed` as cutBricks takes it).
Bricks cutGrid(const core::Model& model, const core::State& state, const core::Vec3i& parts,
               const std::vector<double>& speed = {});

// The halo every rank holds copies within: two of the largest radius and two skins. The
// candidate list reaches r_i + r_j + skin from an element, and each element moves at most half
// a skin before the list is rebuilt, so every candidate partner of an owned element, and every
// sphere overlapping an owned element's cells, is held, whether the bricks were cut at the
// list's build or between builds.
double haloWidth(const core::Model& model, const core::State& state);

}  // namespace qs::dist
