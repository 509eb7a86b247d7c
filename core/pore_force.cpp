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
//    face's pressure half a cell away, zero at a closed face, and at an inflow face the
//    gradient that drives its inflow by Darcy's law.
//
// With the centre rule (no cut areas) the pressure difference is spread instead: -grad u_c V_i.
#include <algorithm>
#include <limits>
#include <numbers>

#include "core/integrate.h"
#include "core/parallel.h"
#include "core/pore_water.h"

namespace qs::core {

namespace {

// The excess pressure's force on one sphere: its cut faces' pressure differences (part 1) and
// its share of its cells' drag, from the cells' pressures u(c) and force factors factor(c).
template <class U, class Factor>
[[gnu::always_inline]] inline Vec3 cutFaceAndDragForce(const SpherePieces& sp, U&& u,
                                                       Factor&& factor) {
  Vec3 f = Vec3::Zero();
  forEachCutFace(sp, [&](int a, int m_lo, int m_hi, double area) {
    f[a] -= area * (u(sp.cell[m_hi]) - u(sp.cell[m_lo]));
  });
  forEachPiece(sp, [&](int m, double vol) { f += vol * factor(sp.cell[m]); });
  return f;
}

// The same for a sphere of volume v (with the centre rule: the gradient over its volume and
// its drag share), from the state's pressures and the workspace's force factors.
[[gnu::always_inline]] inline Vec3 excessForce(const SpherePieces& sp, const FluidState& fs,
                                               const FluidWorkspace& fw, double v,
                                               bool centre_rule) {
  const auto factor = [&](int c) -> const Vec3& { return fw.force_factor[c]; };
  if (!centre_rule) {
    return cutFaceAndDragForce(sp, [&](int c) { return fs.pressure[c]; }, factor);
  }
  Vec3 f = -v * fw.gradient[sp.cell[0]];
  forEachPiece(sp, [&](int m, double vol) { f += vol * factor(sp.cell[m]); });
  return f;
}

}  // namespace

Vec3 excessWaterForce(const Model& model, const State& state, const Workspace& ws) {
  const FluidModel& fm = model.fluid;
  const FluidWorkspace& fw = ws.fluid;
  const std::size_t n = state.size();
  if (!fm.enabled || fw.pieces.size() < n || fw.force_factor.size() != static_cast<std::size_t>(fm.grid.count())) {
    return Vec3::Zero();
  }
  const OpenFaces open = openFaces(fm);
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = state.radius[i];
    if (outOfWater(fm, open, state.x[i], r, state.type[i])) continue;
    const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    sum += excessForce(fw.pieces[i], state.fluid, fw, v, fm.centre_rule);
  }
  return sum;
}

void addFluidForces(const Model& model, State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  const CellGrid& g = fm.grid;
  const FluidState& fs = state.fluid;
  FluidWorkspace& fw = ws.fluid;
  prepareFluidWorkspace(model, state, ws);
  const std::size_t n = state.size();
  std::array<double, 6> u_face{};
  for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], state.time);
  const double vc = g.cellVolume();
  const bool centre_rule = fm.centre_rule;

  const OpenFaces open = openFaces(fm);
  // The gradient an inflow face implies (Darcy: the inflow velocity v = q / A through it is
  // -K/gamma_w du/dx along the inward normal), per face, before the cells' Kozeny-Carman factor:
  // du/dx = -v/mobility at the - face, +v/mobility at the + face.
  std::array<double, 6> inflow_gradient{};
  for (int a = 0; a < 3; ++a) {
    if (g.periodic[a]) continue;
    for (int side = 0; side < 2; ++side) {
      const FaceBoundary& face = fm.faces[2 * a + side];
      if (face.condition != FaceCondition::kInflowHistory || !(fw.mobility[a] > 0.0)) continue;
      const double area = g.faceArea(a) * (g.count() / g.n[a]);  // the whole face, m^2
      const double v = historyValue(face.times, face.values, state.time) / area;
      inflow_gradient[2 * a + side] = (side ? v : -v) / fw.mobility[a];
    }
  }

  const auto beyond = [&](std::size_t i) {
    return outOfWater(fm, open, state.x[i], state.radius[i], state.type[i]);
  };
  // The cell's Kozeny-Carman factor (1 without), by which an inflow face's gradient is divided.
  const auto kc = [&](int c) {
    return fm.kozeny_carman ? fw.cell_permeability_factor[c] : 1.0;
  };
  const double rho_w = fm.density;
  const Vec3 gravity = model.gravity;
  const int stride[3] = {1, g.n[0], g.n[0] * g.n[1]};
  const int n_blocks = particleBlocks(n);
  // Boundary elements carrying water room are corrected after the pass (below), so the pass
  // may not end their step.
  const bool moved = model.boundary.moving_water_boundary && !centre_rule;
  const bool finish = ws.handoff.finish_elements && !moved;
  // (One process of a shared run: the copies' forces are their owners' to compute.)
  const std::uint8_t* const copy_kind = ws.copy_kind.empty() ? nullptr : ws.copy_kind.data();
  fw.sphere_blocks.reset(n_blocks);
  const Eigen::Vector4d* const factor_pressure = fw.factor_pressure.data();
#pragma omp parallel num_threads(threadCount(model))
  {
    // Per cell: the face-mean gradient, part 1's share of the cell's grains, and the drag per
    // unit solid volume. Part 1 gives the cell half of every cut-face force on either side of
    // each of its faces: across a face of solid area S (the spheres' cross-sections in it,
    // summed by computePoreVolumes) that is -S du / 2.
    // (The cells this process keeps: FluidWorkspace::cell_runs, each along x in one row.)
    const int n_runs = static_cast<int>(fw.cell_runs.size());
#pragma omp for schedule(static)
    for (int k = 0; k < n_runs; ++k) {
      const int c0 = fw.cell_runs[k].begin(g.n[0]), c1 = fw.cell_runs[k].end(g.n[0]);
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
            } else if (fixesPressure(fm.faces[2 * a + 1])) {
              up = (u_face[2 * a + 1] - u) / (0.5 * dx);
            } else {
              up = inflow_gradient[2 * a + 1] / kc(c);
            }
            if (p[a] > 0 || g.periodic[a]) {
              const int d = p[a] > 0 ? c - stride[a] : c + wrap;
              down = (u - fs.pressure[d]) / dx;
              cut_down = -0.5 * fw.face_solid_area[d][a] * (u - fs.pressure[d]);
            } else if (fixesPressure(fm.faces[2 * a])) {
              down = (u - u_face[2 * a]) / (0.5 * dx);
            } else {
              down = inflow_gradient[2 * a] / kc(c);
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
        const double solid = dragSharingVolume(fm, fs.pore_volume[c]);
        if (centre_rule) part1 = -grad * (vc - fs.pore_volume[c]);
        fw.force_factor[c] = (-grad * vc - part1) / solid;
        fw.factor_pressure[c] << fw.force_factor[c], u;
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
        const std::size_t ahead = std::min(i + kPrefetchAhead, n - 1);
        prefetchPieces(fw.pieces, ahead, true, true, fw.piece_mask[ahead] == 7);
        const double r = state.radius[i];
        const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
        const bool copy = copy_kind != nullptr && copy_kind[i] != kOwnElement;
        // (Without the centre rule, from FluidWorkspace::factor_pressure: the same values.)
        const Vec3 f = copy || beyond(i) ? Vec3::Zero()
                       : centre_rule     ? excessForce(sp, fs, fw, v, true)
                                         : cutFaceAndDragForce(
                                           sp, [&](int c) { return factor_pressure[c][3]; },
                                           [&](int c) { return factor_pressure[c].head<3>(); });
        state.force[i] += f - (rho_w * v) * gravity;
      }
      if (finish) finishElements(model, ws.handoff.inputs, state, blockBegin(n, n_blocks, block), block_end);
    });
  }
  if (moved) {
    // A boundary element carrying the water room dv moves that room with it (boundary.h), so
    // for the water it is a body of net volume V - dv: its cut-face forces and its drag share
    // are (1 - dv/V) of a grain's. The cut-face part is then -dE/dx of the water's energy
    // along every axis (the room's share of the cells' pore volume, dv V_m / V, moves across the
    // faces with the pieces); without it an element that bulged out by more than its volume
    // (dv > V, 4r/3 of outward travel) is pushed towards the lower pressure its own room makes
    // ahead of it and runs away along the face. The drag share matches the cells' face solid
    // areas and solid volumes, which count the element at its net volume too, so each cell's
    // skeleton still carries exactly -grad u V_cell. Serial, in particle order, over the few
    // elements the pore-volume stage listed.
    for (int k = 0; k < kSumChunks; ++k) {
      const std::size_t at = sumChunkBegin(ws, n, k);
      for (std::int32_t j = 0; j < fw.n_passing_on[k]; ++j) {
        const std::size_t i = static_cast<std::size_t>(fw.passing_on[at + j]);
        const double f = fw.moved_fraction[at + j];
        if (beyond(i)) continue;
        const SpherePieces& sp = fw.pieces[i];
        Vec3 water = Vec3::Zero();  // the grain's cut-face force and drag share
        forEachCutFace(sp, [&](int a, int m_lo, int m_hi, double area) {
          water[a] -= area * (fs.pressure[sp.cell[m_hi]] - fs.pressure[sp.cell[m_lo]]);
        });
        forEachPiece(sp, [&](int m, double vol) { water += vol * fw.force_factor[sp.cell[m]]; });
        state.force[i] -= f * water;
      }
    }
  }
  ws.handoff.elements_finished = finish;
}

}  // namespace qs::core
