// Forces of the water on the elements (seed point 3, eq. 2), and buoyancy.
//
// Split. The water pressure is hydrostatic plus the excess u. The hydrostatic part integrates
// over a grain's surface to buoyancy, -rho_w V_i g (Archimedes). The excess part acts twice on the
// skeleton: as the gradient force on the grains' own volume, -grad u V_i (eq. 2: i gamma_w V),
// and as the drag of the water flowing through the pores, which in steady Darcy flow balances the
// gradient acting on the pore water, -grad u n V_cell per cell. Together the skeleton of a cell
// carries -grad u V_cell = i gamma_w V_cell: the seepage force per unit total volume. Shared out
// in proportion to solid volume, element i gets
//     F_i = sum over the cells c it overlaps of -grad u_c v_ic / (1 - n_c),
// with v_ic its volume in c (the pieces of the pore-volume stage) and n_c the cell's porosity,
// so that the sum over the elements is exactly sum_c -grad u_c V_cell. The cell gradient is the
// mean of the gradients across its two faces per axis (the ones the Darcy flow uses): to the
// neighbour's centre, to a drained face's pressure half a cell away, and zero at a closed face
// (no flow through it). In water-only cells 1 - n is floored at 1 - force_porosity_max.
#include <algorithm>
#include <numbers>

#include "core/parallel.h"
#include "core/pore_water.h"

namespace qs::core {

void addFluidForces(const Model& model, State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  const CellGrid& g = fm.grid;
  const FluidState& fs = state.fluid;
  FluidWorkspace& fw = ws.fluid;
  prepareFluidWorkspace(model, state, ws);
  const int n_cells = g.count();
  std::array<double, 6> u_face{};
  for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], state.time);
  const double vc = g.cellVolume();
  const double solid_min = 1.0 - fm.force_porosity_max;

#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (int c = 0; c < n_cells; ++c) {
    const Vec3i p = g.cell(c);
    const double u = fs.pressure[c];
    Vec3 grad;
    for (int a = 0; a < 3; ++a) {
      const double dx = g.width[a];
      double up = 0.0, down = 0.0;  // gradients across the + and - faces, Pa/m
      if (g.n[a] > 1 || !g.periodic[a]) {
        Vec3i q = p;
        if (p[a] + 1 < g.n[a] || g.periodic[a]) {
          q[a] = (p[a] + 1) % g.n[a];
          up = (fs.pressure[g.index(q)] - u) / dx;
        } else if (fm.faces[2 * a + 1].condition != FaceCondition::kClosed) {
          up = (u_face[2 * a + 1] - u) / (0.5 * dx);
        }
        if (p[a] > 0 || g.periodic[a]) {
          q[a] = (p[a] + g.n[a] - 1) % g.n[a];
          down = (u - fs.pressure[g.index(q)]) / dx;
        } else if (fm.faces[2 * a].condition != FaceCondition::kClosed) {
          down = (u - u_face[2 * a]) / (0.5 * dx);
        }
      }
      grad[a] = 0.5 * (up + down);
    }
    const double solid = std::max(1.0 - fs.pore_volume[c] / vc, solid_min);
    fw.force_factor[c] = -grad / solid;
  }

  const std::size_t n = state.size();
  const double rho_w = fm.density;
  const Vec3 gravity = model.gravity;
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    const SpherePieces& sp = fw.pieces[i];
    Vec3 f = Vec3::Zero();
    for (int k = 0; k < sp.count; ++k) f += sp.volume[k] * fw.force_factor[sp.cell[k]];
    const double r = state.radius[i];
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    state.force[i] += f - (rho_w * v) * gravity;
  }
}

}  // namespace qs::core
