// Forces of the water on the elements (seed point 3, eq. 2), and buoyancy.
//
// Split. The water pressure is hydrostatic plus the excess u. The hydrostatic part integrates
// over a grain's surface to buoyancy, -rho_w V_i g (Archimedes). The excess part acts on the
// skeleton in two ways, which together make the seepage force -grad u per unit TOTAL volume
// (i gamma_w, so that boiling starts at i_c = (G_s - 1)/(1 + e)):
//
// 1. Pressure difference (eq. 2's i gamma_w V, the grains' own volume): u is constant in a cell,
//    so it pushes on a grain only where a cell face cuts it: across a face between cells c and d
//    the grain feels -(u_d - u_c) a_i along the face normal, a_i its cross-section in the face
//    (the pieces of the pore-volume stage). This is exactly -dE/dx_i of the water's stored energy
//    (dE = -sum_c u_c dPV_c and dPV_c/dx_i = -/+ a_i), so the undrained coupling conserves energy
//    and drainage only dissipates it. (Spreading -grad u V_i over every grain of a cell instead
//    pushes grains whose motion does no work on the water; it pumped energy into a settling
//    column until it blew up.) Summed over a face, the cut areas are the face's solid area,
//    (1 - n) A on average: the gradient force (1 - n) i gamma_w per unit volume.
// 2. Drag: in steady Darcy flow the pore water is in equilibrium, so what the pressure field
//    puts on the cell's water, -grad u V_cell minus what part 1 already gave the grains, is
//    passed to the skeleton by viscous drag (about -grad u n V_cell). Each cut-face force counts
//    half to each of its two cells (summed per face: the face's solid area, from the pore-volume
//    stage, times the pressure difference across it); the rest is shared among the cell's
//    grains by their volume in it. Each cell's skeleton thus carries exactly -grad u_c V_cell,
//    and the whole skeleton i gamma_w V_total in steady seepage. In water-only cells (above the
//    bed) the sharing volume is floored at (1 - force_porosity_max) V_cell so a lone grain does
//    not take a whole cell's drag. The cell gradient is the mean of the gradients across its
//    two faces per axis (those the Darcy flow uses): to the neighbour's centre, to a drained
//    face's pressure half a cell away, and zero at a closed face.
//
// With the centre rule (no cut areas) the pressure difference is spread instead: -grad u_c V_i.
#include <algorithm>
#include <limits>
#include <numbers>

#include "core/integrate.h"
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
  const std::size_t n = state.size();
  std::array<double, 6> u_face{};
  for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], state.time);
  const double vc = g.cellVolume();
  const bool centre_rule = fm.centre_rule;

  // Beyond an open (drained or prescribed) face the water is at its face pressure and at rest:
  // a sphere wholly beyond one (a grain thrown out of the bed above the drained top) feels
  // buoyancy only. (The outer cells reach to infinity for the volumes, so without this it would
  // keep the top cell's seepage force however far it rose.)
  Vec3 open_lo = Vec3::Constant(-std::numeric_limits<double>::infinity());
  Vec3 open_hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  for (int a = 0; a < 3; ++a) {
    if (g.periodic[a]) continue;
    if (fm.faces[2 * a].condition != FaceCondition::kClosed) open_lo[a] = g.origin[a];
    if (fm.faces[2 * a + 1].condition != FaceCondition::kClosed) {
      open_hi[a] = g.origin[a] + g.n[a] * g.width[a];
    }
  }

  const double solid_min = (1.0 - fm.force_porosity_max) * vc;
  const double rho_w = fm.density;
  const Vec3 gravity = model.gravity;
  const int stride[3] = {1, g.n[0], g.n[0] * g.n[1]};
  const int n_blocks = particleBlocks(n);
  const bool finish = ws.finish_elements;
  fw.sphere_blocks.reset(n_blocks);
#pragma omp parallel num_threads(threadCount(model))
  {
    // Per cell: the face-mean gradient, part 1's share of the cell's grains, and the drag per
    // unit solid volume. Part 1 gives the cell half of every cut-face force on either side of
    // each of its faces: across a face of solid area S (the spheres' cross-sections in it,
    // summed by computePoreVolumes) that is -S du / 2.
#pragma omp for schedule(static)
    for (int c0 = 0; c0 < n_cells; c0 += kCellBlock) {
      const int c1 = std::min(n_cells, c0 + kCellBlock);
      Vec3i p = g.cell(c0);  // the cell's (j, k, l), stepped along with c
      for (int c = c0; c < c1; ++c) {
        const double u = fs.pressure[c];
        Vec3 grad, part1;
        for (int a = 0; a < 3; ++a) {
          const double dx = g.width[a];
          const int wrap = (g.n[a] - 1) * stride[a];  // from the last cell of a line to its first
          double up = 0.0, down = 0.0;  // gradients across the + and - faces, Pa/m
          double cut_up = 0.0, cut_down = 0.0;  // the cut-face forces across them, N
          if (g.n[a] > 1 || !g.periodic[a]) {
            if (p[a] + 1 < g.n[a] || g.periodic[a]) {
              const int d = p[a] + 1 < g.n[a] ? c + stride[a] : c - wrap;
              up = (fs.pressure[d] - u) / dx;
              cut_up = -0.5 * fw.face_solid_area[c][a] * (fs.pressure[d] - u);
            } else if (fm.faces[2 * a + 1].condition != FaceCondition::kClosed) {
              up = (u_face[2 * a + 1] - u) / (0.5 * dx);
            }
            if (p[a] > 0 || g.periodic[a]) {
              const int d = p[a] > 0 ? c - stride[a] : c + wrap;
              down = (u - fs.pressure[d]) / dx;
              cut_down = -0.5 * fw.face_solid_area[d][a] * (u - fs.pressure[d]);
            } else if (fm.faces[2 * a].condition != FaceCondition::kClosed) {
              down = (u - u_face[2 * a]) / (0.5 * dx);
            }
          }
          grad[a] = 0.5 * (up + down);
          part1[a] = cut_down + cut_up;
        }
        if (++p[0] == g.n[0]) {
          p[0] = 0;
          if (++p[1] == g.n[1]) p[1] = 0, ++p[2];
        }
        fw.gradient[c] = grad;
        const double solid = std::max(vc - fs.pore_volume[c], solid_min);
        if (centre_rule) part1 = -grad * (vc - fs.pore_volume[c]);
        fw.force_factor[c] = (-grad * vc - part1) / solid;
      }
    }

    // Per sphere: part 1 (its cut faces' pressure differences), its share of its cells' drag,
    // buoyancy; then, when step() asks, the end of its step (the water's forces are the last:
    // finishElements), block by block.
    // Dealt (BlockDealer): a core the machine slows is relieved by the other.
    fw.sphere_blocks.run([&](int block) {
      const std::size_t block_end = blockBegin(n, n_blocks, block + 1);
      for (std::size_t i = blockBegin(n, n_blocks, block); i < block_end; ++i) {
        const SpherePieces& sp = fw.pieces[i];
        prefetchPieces(fw.pieces, i + kPrefetchAhead, true, true, !centre_rule);
        const double r = state.radius[i];
        const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
        const Vec3& x = state.x[i];
        const bool beyond =
            (x.array() - r >= open_hi.array()).any() || (x.array() + r <= open_lo.array()).any();
        Vec3 f = Vec3::Zero();
        if (!beyond) {
          if (centre_rule) {
            f = -v * fw.gradient[sp.cell[0]];
          } else {
            forEachCutFace(sp, [&](int a, int m_lo, int m_hi, double area) {
              f[a] -= area * (fs.pressure[sp.cell[m_hi]] - fs.pressure[sp.cell[m_lo]]);
            });
          }
          forEachPiece(sp, [&](int m) { f += sp.volume[m] * fw.force_factor[sp.cell[m]]; });
        }
        state.force[i] += f - (rho_w * v) * gravity;
      }
      if (finish) finishElements(model, state, blockBegin(n, n_blocks, block), block_end);
    });
  }
  ws.elements_finished = finish;
}

}  // namespace qs::core
