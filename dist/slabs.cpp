#include "dist/slabs.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace qs::dist {

int Slabs::owner(double c) const {
  // The last plane not above c (the end slabs take what lies beyond lo and hi).
  const auto it = std::upper_bound(cut.begin() + 1, cut.end() - 1, c);
  return static_cast<int>(it - (cut.begin() + 1));
}

bool Slabs::within(double c, int r, double h) const {
  if (owner(c) == r) return true;
  const int n = ranks();
  const double a = cut[r], b = cut[r + 1];
  if (!periodic) {
    if (r == 0) return c < b + h;
    if (r == n - 1) return c >= a - h;
    return c >= a - h && c < b + h;
  }
  // Distances to the slab's two planes along the period: below a, and above b.
  const double len = hi - lo;
  double below = std::fmod(a - c, len), above = std::fmod(c - b, len);
  if (below < 0.0) below += len;
  if (above < 0.0) above += len;
  return below < h || above < h;
}

Slabs cutSlabs(const core::Model& model, const core::State& state, int ranks) {
  const core::Domain& dom = model.domain;
  const std::size_t n = state.size();
  Slabs s;
  // The longest extent: the period on a periodic axis, the elements' spread on a bounded one.
  core::Vec3 extent = dom.length();
  for (int a = 0; a < 3; ++a) {
    if (dom.periodic[a] || n == 0) continue;
    double x_min = state.x[0][a], x_max = x_min;
    for (const core::Vec3& x : state.x) x_min = std::min(x_min, x[a]), x_max = std::max(x_max, x[a]);
    extent[a] = x_max - x_min;
  }
  for (int a = 1; a < 3; ++a) {
    if (extent[a] > extent[s.axis]) s.axis = a;
  }
  const int a = s.axis;
  s.periodic = dom.periodic[a];
  s.lo = dom.lo[a];
  s.hi = dom.hi[a];
  // Equal counts: plane k at the coordinate of the (k n / ranks)-th element along the axis.
  std::vector<double> c(n);
  for (std::size_t i = 0; i < n; ++i) c[i] = state.x[i][a];
  std::sort(c.begin(), c.end());
  s.cut.assign(static_cast<std::size_t>(ranks) + 1, 0.0);
  s.cut.front() = s.lo;
  s.cut.back() = s.hi;
  const core::CellGrid& g = model.fluid.grid;
  for (int k = 1; k < ranks; ++k) {
    double plane = n > 0 ? c[n * static_cast<std::size_t>(k) / static_cast<std::size_t>(ranks)]
                         : s.lo + (s.hi - s.lo) * k / ranks;
    if (model.fluid.enabled) {
      // On the nearest cell face inside the grid. On a bounded axis not on the grid's ends: its
      // end cells reach out to infinity, so the end slabs, which own every element beyond the
      // grid, must own them.
      const double t = std::round((plane - g.origin[a]) / g.width[a]);
      const double faces = static_cast<double>(g.n[a]);
      const double first = s.periodic ? 0.0 : std::min(1.0, faces);
      const double last = s.periodic ? faces : std::max(faces - 1.0, first);
      plane = g.origin[a] + std::clamp(t, first, last) * g.width[a];
    }
    s.cut[static_cast<std::size_t>(k)] = std::clamp(plane, s.cut[k - 1], s.hi);
  }
  return s;
}

double haloWidth(const core::Model& model, const core::State& state) {
  double r_max = 0.0;
  for (double r : state.radius) r_max = std::max(r_max, r);
  return 2.0 * r_max + 2.0 * model.skin;
}

}  // namespace qs::dist
