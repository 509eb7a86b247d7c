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
//    half to each of its two cells; the rest is shared among the cell's grains by their volume
//    in it. Each cell's skeleton thus carries exactly -grad u_c V_cell, and the whole skeleton
//    i gamma_w V_total in steady seepage. In water-only cells (above the bed) the sharing volume
//    is floored at (1 - force_porosity_max) V_cell so a lone grain does not take a whole cell's
//    drag. The cell gradient is the mean of the gradients across its two faces per axis
//    (those the Darcy flow uses): to the neighbour's centre, to a drained face's pressure half a
//    cell away, and zero at a closed face.
//
// With the centre rule (no cut areas) the pressure difference is spread instead: -grad u_c V_i.
#include <algorithm>
#include <limits>
#include <numbers>

#include "core/parallel.h"
#include "core/pore_water.h"

namespace qs::core {

namespace {

}  // namespace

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
  BlockDealer chunks;
  chunks.reset(kSumChunks);
#pragma omp parallel num_threads(threadCount(model))
  {
    // Part 1 on each sphere, and what it gives each cell's grains: half of every cut-face force
    // to each of its cells, summed chunk by chunk (pore_workspace.h), dealt out as in
    // computePoreVolumes. The chunks' cell ranges are those it found for these pieces.
    if (!centre_rule) {
      chunks.run([&](int k) {
        Vec3* const cut = fw.chunk_cut_force.data() + static_cast<std::size_t>(k) * n_cells;
        const std::size_t begin = chunkBegin(n, k), end = chunkBegin(n, k + 1);
        const auto cells = fw.chunk_cells[k];
        std::fill(cut + cells[0], cut + cells[1], Vec3::Zero());
        for (std::size_t i = begin; i < end; ++i) {
          const SpherePieces& sp = fw.pieces[i];
          prefetchPieces(fw.pieces, i + kPrefetchAhead, true, false, true);
          Vec3 on_sphere = Vec3::Zero();
          forEachCutFace(sp, [&](int a, int m_lo, int m_hi, double area) {
            const double du = fs.pressure[sp.cell[m_hi]] - fs.pressure[sp.cell[m_lo]];
            on_sphere[a] -= area * du;
            const double f = -0.5 * area * du;
            cut[sp.cell[m_lo]][a] += f;
            cut[sp.cell[m_hi]][a] += f;
          });
          fw.cut_face_force[i] = on_sphere;
        }
      });
#pragma omp barrier
    }

    // Per cell: the face-mean gradient and the drag per unit solid volume.
#pragma omp for schedule(static)
    for (int c0 = 0; c0 < n_cells; c0 += kCellBlock) {
      const int c1 = std::min(n_cells, c0 + kCellBlock);
      std::array<Vec3, kCellBlock> cut_sum;
      if (!centre_rule) {
        cut_sum.fill(Vec3::Zero());
        addChunkPartials(fw.chunk_cut_force, fw.chunk_cells, n_cells, c0, c1, cut_sum.data());
      }
      Vec3i p = g.cell(c0);  // the cell's (j, k, l), stepped along with c
      for (int c = c0; c < c1; ++c) {
        const double u = fs.pressure[c];
        Vec3 grad;
        for (int a = 0; a < 3; ++a) {
          const double dx = g.width[a];
          const int wrap = (g.n[a] - 1) * stride[a];  // from the last cell of a line to its first
          double up = 0.0, down = 0.0;  // gradients across the + and - faces, Pa/m
          if (g.n[a] > 1 || !g.periodic[a]) {
            if (p[a] + 1 < g.n[a]) {
              up = (fs.pressure[c + stride[a]] - u) / dx;
            } else if (g.periodic[a]) {
              up = (fs.pressure[c - wrap] - u) / dx;
            } else if (fm.faces[2 * a + 1].condition != FaceCondition::kClosed) {
              up = (u_face[2 * a + 1] - u) / (0.5 * dx);
            }
            if (p[a] > 0) {
              down = (u - fs.pressure[c - stride[a]]) / dx;
            } else if (g.periodic[a]) {
              down = (u - fs.pressure[c + wrap]) / dx;
            } else if (fm.faces[2 * a].condition != FaceCondition::kClosed) {
              down = (u - u_face[2 * a]) / (0.5 * dx);
            }
          }
          grad[a] = 0.5 * (up + down);
        }
        if (++p[0] == g.n[0]) {
          p[0] = 0;
          if (++p[1] == g.n[1]) p[1] = 0, ++p[2];
        }
        fw.gradient[c] = grad;
        const double solid = std::max(vc - fs.pore_volume[c], solid_min);
        const Vec3 part1 = centre_rule ? Vec3(-grad * (vc - fs.pore_volume[c])) : cut_sum[c - c0];
        fw.force_factor[c] = (-grad * vc - part1) / solid;
      }
    }

    // Per sphere: part 1, its share of its cells' drag, buoyancy.
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const SpherePieces& sp = fw.pieces[i];
      prefetchPieces(fw.pieces, i + kPrefetchAhead, true, true, false);
      const double r = state.radius[i];
      const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
      const Vec3& x = state.x[i];
      const bool beyond =
          (x.array() - r >= open_hi.array()).any() || (x.array() + r <= open_lo.array()).any();
      Vec3 f = Vec3::Zero();
      if (!beyond) {
        f = centre_rule ? Vec3(-v * fw.gradient[sp.cell[0]]) : fw.cut_face_force[i];
        forEachPiece(sp, [&](int m) { f += sp.volume[m] * fw.force_factor[sp.cell[m]]; });
      }
      state.force[i] += f - (rho_w * v) * gravity;
    }
  }
}

}  // namespace qs::core
