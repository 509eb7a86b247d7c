// Cell pore volumes (seed point 1): PV = V_cell - (solid volume in the cell), with each sphere's
// volume split exactly among the (at most 2 x 2 x 2) cells it overlaps.
//
// Speed. The split costs nothing for a sphere wholly inside one cell, a cap formula when one
// plane cuts it, one corner volume (sphere_box.h, three arctangents, shared with the cut-face
// areas) for two planes and ten arctangents for three. Each sphere's pieces are kept in the
// workspace with the centre they were computed at; a sphere that has not moved (base plate, a
// frozen skeleton, a settled grain at rest) is skipped. The moved spheres are grouped by their
// split mask and split batch by batch (the split has no branches but the one on the mask, so a
// batch runs without mispredictions). Pieces are computed in parallel into per-particle slots
// and summed per cell serially in particle order, so the result does not depend on the thread
// count.
#include <cmath>
#include <numbers>

#include "core/boundary.h"
#include "core/parallel.h"
#include "core/pore_water.h"
#include "core/sphere_box.h"

namespace qs::core {

namespace {

// floor(t) for |t| < 1e9 (beyond, clamped: a cell index far outside the grid either way).
inline int floorIndex(double t) {
  t = smaller(larger(t, -1.0e9), 1.0e9);
  const int i = static_cast<int>(t);
  return i - (t < i ? 1 : 0);
}

// The cells of the pieces and the plane offsets (the split itself is done in batches by mask,
// see computePoreVolumes). Cells for all eight m (on an unsplit axis both entries are its one
// cell): the per-cell sum and the forces then run without branches. Returns the split mask.
int locateSphere(const CellGrid& g, const Vec3& inv_width, const Vec3& x, double r,
                 SpherePieces& sp, Vec3& plane) {
  int mask = 0;
  std::array<std::array<int, 2>, 3> at;  // per axis: the lower and upper cell's index term
  const int stride[3] = {1, g.n[0], g.n[0] * g.n[1]};
  for (int a = 0; a < 3; ++a) {
    // (A plane within round-off of the sphere's surface may or may not count: its piece is ~0.)
    int lo = floorIndex((x[a] - r - g.origin[a]) * inv_width[a]);
    int hi = floorIndex((x[a] + r - g.origin[a]) * inv_width[a]);
    const int n = g.n[a];
    if (!g.periodic[a]) {
      // The outer cells reach to infinity: nothing of the sphere is lost outside the grid.
      lo = std::clamp(lo, 0, n - 1);
      hi = std::clamp(hi, 0, n - 1);
    }
    hi = std::min(hi, lo + 1);  // cells >= a diameter wide: a second plane cuts nothing
    mask |= (hi > lo ? 1 : 0) << a;
    plane[a] = g.origin[a] + hi * g.width[a] - x[a];
    int c0 = lo, c1 = hi;
    if (c0 < 0 || c0 >= n) c0 = ((c0 % n) + n) % n;  // periodic wrap
    if (c1 < 0 || c1 >= n) c1 = ((c1 % n) + n) % n;
    at[a][0] = c0 * stride[a];
    at[a][1] = c1 * stride[a];
  }
  sp.x = x;
  sp.mask = mask;
  for (int m = 0; m < 8; ++m) {
    sp.cell[m] = at[0][m & 1] + at[1][(m >> 1) & 1] + at[2][(m >> 2) & 1];
  }
  return mask;
}

// The centre rule: the whole sphere in its centre's cell (every entry written, as above).
void centreRulePieces(const CellGrid& g, const Vec3& x, double r, SpherePieces& sp) {
  sp.x = x;
  sp.mask = 0;
  sp.cell.fill(g.index(g.cellOf(x)));
  sp.volume.fill(0.0);
  sp.volume[0] = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  for (auto& row : sp.area) row.fill(0.0);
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
  // 1. Which spheres moved, their cells and plane offsets (mask, or -1: unmoved / centre rule).
  fw.split_plane.resize(n);
  fw.split_mask.resize(n);
  fw.split_order.resize(n);
  std::int8_t* const split_mask = fw.split_mask.data();
  std::int32_t* const order = fw.split_order.data();
  const Vec3 inv_width = g.width.cwiseInverse();
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    SpherePieces& sp = fw.pieces[i];
    int mask = -1;
    if (!(sp.x == state.x[i])) {  // unmoved: the cached pieces are exact
      if (centre_rule) {
        centreRulePieces(g, state.x[i], state.radius[i], sp);
      } else {
        mask = locateSphere(g, inv_width, state.x[i], state.radius[i], sp, fw.split_plane[i]);
      }
    }
    split_mask[i] = static_cast<std::int8_t>(mask);
  }
  // 2. Group them by mask (counting sort, serial): every batch then takes one path through the
  // split, without mispredicted branches, and consecutive spheres overlap in the pipeline.
  std::array<std::int32_t, 9> start{};
  for (std::size_t i = 0; i < n; ++i) ++start[split_mask[i] + 1];
  const std::int32_t n_split = static_cast<std::int32_t>(n) - start[0];
  start[0] = 0;
  for (int m = 0; m < 8; ++m) start[m + 1] += start[m];
  for (std::size_t i = 0; i < n; ++i) {
    const int mask = split_mask[i];
    if (mask >= 0) order[start[mask]++] = static_cast<std::int32_t>(i);
  }
  // 3. The splits, each sphere on its own (so neither the grouping nor the thread count
  // changes a result).
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::int32_t j = 0; j < n_split; ++j) {
    const std::size_t i = static_cast<std::size_t>(order[j]);
    SpherePieces& sp = fw.pieces[i];
    sphereSplitPieces(state.radius[i], fw.split_plane[i], sp.mask, sp.volume, sp.area);
  }
  // 4. Per cell, serially in particle order (absent pieces are zeros: adding them changes
  // nothing, and the loop has no branches).
  std::fill(fw.solid.begin(), fw.solid.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const SpherePieces& sp = fw.pieces[i];
    for (int m = 0; m < 8; ++m) fw.solid[sp.cell[m]] += sp.volume[m];
  }
  const double vc = g.cellVolume();
  for (std::size_t c = 0; c < fw.solid.size(); ++c) fs.pore_volume[c] = vc - fw.solid[c];
  if (model.boundary.moving_water_boundary) addMovedBoundaryVolume(model, state, fw);
}

}  // namespace qs::core
