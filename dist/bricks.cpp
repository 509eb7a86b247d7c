#include "dist/bricks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/pore_workspace.h"

namespace qs::dist {

int AxisCuts::owner(double c) const {
  // The last plane not above c (the end parts take what lies beyond lo and hi).
  const auto it = std::upper_bound(cut.begin() + 1, cut.end() - 1, c);
  return static_cast<int>(it - (cut.begin() + 1));
}

bool AxisCuts::within(double c, int k, double h) const {
  if (owner(c) == k) return true;
  const int n = parts();
  const double a = cut[k], b = cut[k + 1];
  if (!periodic) {
    if (n == 1) return true;
    if (k == 0) return c < b + h;
    if (k == n - 1) return c >= a - h;
    return c >= a - h && c < b + h;
  }
  // Distances to the part's two planes along the period: below a, and above b.
  const double len = hi - lo;
  double below = std::fmod(a - c, len), above = std::fmod(c - b, len);
  if (below < 0.0) below += len;
  if (above < 0.0) above += len;
  return below < h || above < h;
}

bool Bricks::within(const core::Vec3& x, int r, double h) const {
  const int nx = axis[0].parts(), ny = axis[1].parts();
  const int i = r % nx, j = (r / nx) % ny, k = r / (nx * ny);
  return axis[0].within(x[0], i, h) && axis[1].within(x[1], j, h) && axis[2].within(x[2], k, h);
}

std::string Bricks::shape() const {
  return std::to_string(axis[0].parts()) + " x " + std::to_string(axis[1].parts()) + " x " +
         std::to_string(axis[2].parts());
}

namespace {

// The elements' extent along each axis (the domain's on a periodic one).
core::Vec3 extentOf(const core::Model& model, const core::State& state) {
  const core::Domain& dom = model.domain;
  core::Vec3 extent = dom.length();
  for (int a = 0; a < 3; ++a) {
    if (dom.periodic[a] || state.size() == 0) continue;
    double x_min = state.x[0][a], x_max = x_min;
    for (const core::Vec3& x : state.x) x_min = std::min(x_min, x[a]), x_max = std::max(x_max, x[a]);
    extent[a] = x_max - x_min;
  }
  return extent;
}

// Axis a cut into `parts` of equal element counts (or, with `share`, part k holding that
// fraction of them), the planes on cell faces with water.
AxisCuts cutAxis(const core::Model& model, const core::State& state, int a, int parts,
                 const std::vector<double>& share = {}) {
  AxisCuts s;
  const core::Domain& dom = model.domain;
  s.periodic = dom.periodic[a];
  s.lo = dom.lo[a];
  s.hi = dom.hi[a];
  const std::size_t n = state.size();
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = state.x[i][a];
  std::sort(c.begin(), c.end());
  s.cut.assign(static_cast<std::size_t>(parts) + 1, 0.0);
  s.cut.front() = s.lo;
  s.cut.back() = s.hi;
  const core::CellGrid& g = model.fluid.grid;
  double below = 0.0;  // the fraction of the elements below plane k
  for (int k = 1; k < parts; ++k) {
    // (Equal counts in integers: the element at n k / parts exactly.)
    std::size_t at = n * static_cast<std::size_t>(k) / static_cast<std::size_t>(parts);
    if (!share.empty() && n > 0) {
      below += share[k - 1];
      at = std::min(n - 1, static_cast<std::size_t>(std::max(0.0, below * static_cast<double>(n))));
    }
    double plane = n > 0 ? c[at] : s.lo + (s.hi - s.lo) * k / parts;
    if (model.fluid.enabled) {
      // On the nearest cell face inside the grid (a cell, and its sums, then lies in one
      // brick); on a bounded axis not on the grid's ends (its end cells reach out to infinity,
      // so the end parts, which own every element beyond the grid, must own them).
      const double t = std::round((plane - g.origin[a]) / g.width[a]);
      const double first = s.periodic ? 0.0 : std::min(1.0, static_cast<double>(g.n[a]));
      const double last = s.periodic ? g.n[a] : std::max(g.n[a] - 1.0, first);
      plane = g.origin[a] + std::clamp(t, first, last) * g.width[a];
    }
    s.cut[static_cast<std::size_t>(k)] = std::clamp(plane, s.cut[k - 1], s.hi);
  }
  return s;
}

}  // namespace

Bricks cutGrid(const core::Model& model, const core::State& state, const core::Vec3i& parts,
               const std::vector<double>& speed) {
  Bricks b;
  const int ranks = parts[0] * parts[1] * parts[2];
  const bool weighted = static_cast<int>(speed.size()) == ranks;
  double total = 0.0;
  for (int r = 0; weighted && r < ranks; ++r) total += speed[r];
  for (int a = 0; a < 3; ++a) {
    // Part k of axis a holds the ranks' share of the speed whose brick index there is k.
    std::vector<double> share;
    if (weighted && total > 0.0) {
      share.assign(static_cast<std::size_t>(parts[a]), 0.0);
      for (int r = 0; r < ranks; ++r) {
        const int ijk[3] = {r % parts[0], (r / parts[0]) % parts[1], r / (parts[0] * parts[1])};
        share[static_cast<std::size_t>(ijk[a])] += speed[r] / total;
      }
    }
    b.axis[a] = cutAxis(model, state, a, parts[a], share);
  }
  return b;
}

Bricks cutSlabs(const core::Model& model, const core::State& state, int axis, int parts) {
  core::Vec3i p = core::Vec3i::Ones();
  p[axis] = parts;
  return cutGrid(model, state, p);
}

Bricks cutBricks(const core::Model& model, const core::State& state, int ranks,
                 const std::vector<double>& speed) {
  const core::Vec3 extent = extentOf(model, state);
  const double h = haloWidth(model, state);
  // The grid of parts (p_x p_y p_z = ranks) whose cut planes have the least area (the copies a
  // rank holds go with it), among those whose parts are two halos thick; if none is, the one
  // with the thickest thinnest part. On a tie, the fewer axes cut (slabs first). With water,
  // first those with a tile of the pressure solve for each part along each axis cut (with
  // fewer, some ranks would solve nothing).
  const core::CellGrid& g = model.fluid.grid;
  const auto fits = [&](const core::Vec3i& p) {
    if (!model.fluid.enabled) return true;
    for (int a = 0; a < 3; ++a) {
      if (p[a] > 1 && (g.n[a] + core::kTileEdge - 1) / core::kTileEdge < p[a]) return false;
    }
    return true;
  };
  core::Vec3i best = core::Vec3i::Zero();
  double best_area = std::numeric_limits<double>::infinity(), best_thin = -1.0;
  int best_axes = 4;
  bool best_thick = false, best_fits = false;
  for (int px = 1; px <= ranks; ++px) {
    if (ranks % px != 0) continue;
    for (int py = 1; py <= ranks / px; ++py) {
      if ((ranks / px) % py != 0) continue;
      const core::Vec3i p(px, py, ranks / px / py);
      double area = 0.0, thin = std::numeric_limits<double>::infinity();
      int axes = 0;
      for (int a = 0; a < 3; ++a) {
        if (p[a] == 1) continue;
        // (A layer of elements counts at least a halo thick.)
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        const int planes = model.domain.periodic[a] ? p[a] : p[a] - 1;
        area += planes * std::max(extent[b], h) * std::max(extent[c], h);
        thin = std::min(thin, extent[a] / p[a]);
        ++axes;
      }
      const bool thick = thin >= 2.0 * h;
      const double scale = 1e-9 * (best_area < std::numeric_limits<double>::infinity() ? best_area : 0.0);
      const bool better_area = area < best_area - scale ||
                               (area <= best_area + scale && axes < best_axes);
      const bool fit = fits(p);
      const bool better =
          (thick && (!best_thick || better_area)) || (!thick && !best_thick && thin > best_thin);
      if ((fit && !best_fits) || (fit == best_fits && better)) {
        best = p, best_area = area, best_thin = thin, best_thick = thick, best_axes = axes;
        best_fits = fit;
      }
    }
  }
  return cutGrid(model, state, best, speed);
}

double haloWidth(const core::Model& model, const core::State& state) {
  double r_max = 0.0;
  for (double r : state.radius) r_max = std::max(r_max, r);
  return 2.0 * r_max + 2.0 * model.skin;
}

}  // namespace qs::dist
