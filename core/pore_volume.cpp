// Cell pore volumes (seed point 1): PV = V_cell - (solid volume in the cell), with each sphere's
// volume split exactly among the (at most 2 x 2 x 2) cells it overlaps.
//
// Speed. The split costs nothing for a sphere wholly inside one cell, a cap formula when one
// plane cuts it, one corner volume (sphere_box.h) for two planes and four for three. Each
// sphere's pieces are kept in the workspace with the centre they were computed at; a sphere that
// has not moved (base plate, a frozen skeleton, a settled grain at rest) is skipped. Pieces are
// computed in parallel into per-particle slots and summed per cell serially in particle order,
// so the result does not depend on the thread count.
#include <cmath>
#include <numbers>

#include "core/boundary.h"
#include "core/parallel.h"
#include "core/pore_water.h"
#include "core/sphere_box.h"

namespace qs::core {

namespace {

void splitSphere(const CellGrid& g, bool centre_rule, const Vec3& x, double r, SpherePieces& sp) {
  const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  sp.x = x;
  if (centre_rule) {
    sp.mask = 0;
    sp.cell[0] = g.index(g.cellOf(x));
    sp.volume[0] = v;
    return;
  }
  Vec3i base;
  Vec3 plane = Vec3::Zero();
  std::array<bool, 3> split{};
  for (int a = 0; a < 3; ++a) {
    int lo = static_cast<int>(std::floor((x[a] - r - g.origin[a]) / g.width[a]));
    int hi = static_cast<int>(std::floor((x[a] + r - g.origin[a]) / g.width[a]));
    if (!g.periodic[a]) {
      // The outer cells reach to infinity: nothing of the sphere is lost outside the grid.
      lo = std::clamp(lo, 0, g.n[a] - 1);
      hi = std::clamp(hi, 0, g.n[a] - 1);
    }
    hi = std::min(hi, lo + 1);  // cells >= a diameter wide: a second plane cuts nothing
    base[a] = lo;
    split[a] = hi > lo;
    plane[a] = g.origin[a] + hi * g.width[a] - x[a];
  }
  sp.mask = (split[0] ? 1 : 0) | (split[1] ? 2 : 0) | (split[2] ? 4 : 0);
  for (int m = 0; m < 8; ++m) {
    if (m & ~sp.mask) continue;
    Vec3i c = base + Vec3i(m & 1, (m >> 1) & 1, (m >> 2) & 1);
    for (int a = 0; a < 3; ++a) c[a] = ((c[a] % g.n[a]) + g.n[a]) % g.n[a];  // periodic wrap
    sp.cell[m] = g.index(c);
  }
  if (sp.mask == 0) {
    sp.volume[0] = v;
    return;
  }
  sp.volume = sphereSplitVolumes(r, plane, split);
  // Cross-sections in the cut faces, for the pressure-difference force (pore_force.cpp).
  for (int a = 0; a < 3; ++a) {
    if (!split[a]) continue;
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const int lo = std::min(b, c), hi = std::max(b, c);
    const double rho = std::sqrt(std::max((r - plane[a]) * (r + plane[a]), 0.0));
    sp.area[a] = discSplitAreas(rho, {plane[lo], plane[hi]}, {split[lo], split[hi]});
  }
}

// The water's boundary moves with the side and plate elements (boundary.h): each adds its
// pass-on area times its outward travel to its cells, shared by its volume pieces. Serial, in
// particle order (only boundary elements do anything).
void addMovedBoundaryVolume(const Model& model, State& state, const FluidWorkspace& fw) {
  const BoundaryModel& b = model.boundary;
  std::vector<double>& pv = state.fluid.pore_volume;
  for (std::size_t i = 0; i < state.size(); ++i) {
    const PassOn p = pressurePassOn(b, state.type[i], state.radius[i]);
    if (p.area == 0.0) continue;
    const double dv = p.area * p.sign * (state.travel[i][p.axis] - p.reference);
    const SpherePieces& sp = fw.pieces[i];
    double v = 0.0;
    for (int m = 0; m < 8; ++m) {
      if (!(m & ~sp.mask)) v += sp.volume[m];
    }
    for (int m = 0; m < 8; ++m) {
      if (m & ~sp.mask) continue;
      pv[sp.cell[m]] += dv * (sp.volume[m] / v);
    }
  }
}

}  // namespace

void computePoreVolumes(const Model& model, State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  FluidState& fs = state.fluid;
  if (fs.pressure.size() != static_cast<std::size_t>(fm.grid.count())) {
    initFluid(model, state, ws);
    return;
  }
  prepareFluidWorkspace(model, state, ws);
  FluidWorkspace& fw = ws.fluid;
  const std::size_t n = state.size();
  const CellGrid& g = fm.grid;
  const bool centre_rule = fm.centre_rule;
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    SpherePieces& sp = fw.pieces[i];
    if (sp.x == state.x[i]) continue;  // unmoved: the cached pieces are exact
    splitSphere(g, centre_rule, state.x[i], state.radius[i], sp);
  }
  std::fill(fw.solid.begin(), fw.solid.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const SpherePieces& sp = fw.pieces[i];
    for (int m = 0; m < 8; ++m) {
      if (m & ~sp.mask) continue;
      fw.solid[sp.cell[m]] += sp.volume[m];
    }
  }
  const double vc = g.cellVolume();
  for (std::size_t c = 0; c < fw.solid.size(); ++c) fs.pore_volume[c] = vc - fw.solid[c];
  if (model.boundary.moving_water_boundary) addMovedBoundaryVolume(model, state, fw);
}

}  // namespace qs::core
