// Excess pore pressure and Darcy flow (seed points 2 and 4, eqs. 1 and 3).
//
// Formulation. Each cell keeps its water content W (m^3 of water at zero excess pressure), which
// only flow and sources change, and the pressure is derived from it and the current pore volume:
//     u = E_w (W - PV) / PV.
// This reduces to eq. 1: with no flow W is fixed, so from one step to the next
//     u_t - u_{t-1} = E_w W (1/PV_t - 1/PV_{t-1}) = E_w (PV_{t-1} - PV_t)/PV_{t-1} * (W/PV_t),
// and W/PV_t = 1 + u_t/E_w = 1 to first order in u/E_w (~1e-5): Delta P_t of eq. 1. Because u is
// a function of the state, never an accumulated sum of increments, round-off cannot build up over
// millions of steps, and sum W changes only by what crosses the boundary, exactly.
//
// Flow. Darcy between face neighbours c, d (eq. 3 with i = -(u_d - u_c)/(gamma_w dx)):
//     Q_cd = T (u_c - u_d),   T = K_a A_a / (gamma_w dx_a)   (m^3/s; A_a the face area),
// and to a drained face at excess pressure u_b half a cell away, Q = 2T (u_b - u_c).
// Backward Euler over the step h with the pore volumes at its end:
//     W_c' = W_c + h [ sum_d T (u_d' - u_c') + sum_b 2T (u_b - u_c') ] + S_c,
//     u_c' = E_w (W_c' - PV_c)/PV_c   <=>   W_c' = PV_c + (PV_c/E_w) u_c',
// which is the symmetric positive definite system
//     (PV_c/E_w) u_c' + h sum T (u_c' - u_d') + h sum 2T u_c' = W_c - PV_c + S_c + h sum 2T u_b,
// solved by conjugate gradients from the last pressure (SSOR preconditioned, see solvePressure).
// The flows are then taken from the solution and applied to W face by face (each face adds to one
// cell what it takes from the other), and u is derived from W again: the solver's tolerance only
// decides how close that u is to the solver's (to max |residual_c| E_w/PV_c), never whether water
// is conserved.
//
// The water the grains carry (FluidModel::grain_advection). Darcy's K gives the discharge relative
// to the grains, n (v_w - v_s) = -(K/gamma_w) grad u; through a fixed face the water's flux is
// that plus n v_s. Without it a consolidating soil over a closed base, whose mixture does not
// cross a fixed plane ((1 - n) v_s + n v_w = 0), drains 1/(1 - n) = 1 + e times too fast. The
// flux the grains carry through face f between cells c and d along axis a is
//     C_f = (A - S_f) (m_c + m_d)_a / 2,
// S_f the face's solid area (the pore-volume stage's), m_c the velocity of cell c's grains
// weighted as its drag is shared (their volume moments over the drag's sharing volume,
// pore_force.cpp). That is the transpose of the drag: the drag on cell c is
// -(1/2) sum over its two a-faces of (A - S_f)(u_hi - u_lo), so sum_c drag_c . m_c =
// -sum_f C_f (u_d - u_c), and the power the drag puts into the grains is what the carried water
// takes from the water's stored energy (the coupling stays energy-conserving). Through a drained
// face, where the drag takes the gradient to the face half a cell away, the carried flux is
// A m_c (with the centre rule, whose drag is -grad u PV, the porosity times those). C is
// explicit in the grains' velocity (v^{n+1/2}, the one that moved them over the step): it goes
// to the right-hand side and the matrix stays as it is.
// Over a step S_f is the mean of its values at the step's two ends (the start's kept in
// FluidState::face_solid_area). The pore volumes change by the solid's exact flux, the integral
// of S v over the step; the carried water has to match it to the step's second order, or a bed
// moving undrained through the cells would leave a first-order error in h v dS behind every
// step, which E_w turns into pressure (a bed translating 5 um a step through nearly impermeable
// water swung by 1.9 MPa with the end's area, by 6.5 kPa with the mean, and by a quarter of that
// at half the step: GrainAdvection.RigidlyTranslatingBedCarriesItsWater). The drag takes the
// end's area, so the two are each other's transpose to first order in h.
//
// The seed's explicit update is the same with u taken at the start of each sub-step; it is stable
// while h_sub * max_c (2 sum_d T + sum_b 2T)/(PV_c/E_w) <= 2 (Gershgorin), so the step is split
// into that many sub-steps automatically.
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/exact_sum.h"
#include "core/exchange.h"
#include "core/parallel.h"
#include "core/pore_water.h"

namespace qs::core {

namespace {

// Faces of the region: 2a is the - face of axis a, 2a + 1 the + face. A bounded face whose
// pressure is fixed (drained, pressure history) conducts to its pressure half a cell away.
inline bool boundedFaceOpen(const FluidModel& fm, int f) {
  return !fm.grid.periodic[f / 2] && fixesPressure(fm.faces[f]);
}

inline double derivedPressure(double e_w, double w, double pv) { return e_w * (w - pv) / pv; }

// Conductance of face f this step, K_a/gamma_w * (A/dx), m^3/(s Pa) (Kozeny-Carman: times the
// harmonic mean of the two cells' factors). Read from the model every step, so that a run may
// change K (packing, then test) with the same workspace.
inline double faceConductance(const FluidModel& fm, const FluidWorkspace& fw, std::size_t f) {
  const CellFace& cf = fw.faces[f];
  const double t = fw.mobility[cf.axis] * fw.face_conductance[f];
  if (!fm.kozeny_carman) return t;
  const double a = fw.cell_permeability_factor[cf.c];
  const double b = fw.cell_permeability_factor[cf.d];
  return t * (2.0 * a * b / (a + b));
}

inline double boundaryConductance(const FluidModel& fm, const FluidWorkspace& fw, int c, int f) {
  const double t = fw.mobility[f / 2] * fw.boundary_conductance[6 * c + f];
  return fm.kozeny_carman ? t * fw.cell_permeability_factor[c] : t;
}

// The water the grains carry across internal face f over the step, as a rate (m^3/s): its
// open area times the mean of its two cells' carried velocities, added to the cells' nets.
inline void carryAcross(const FluidModel& fm, FluidWorkspace& fw, const FluidState& fs,
                        const std::vector<Vec3>& start_area, double vc, int f) {
  const CellFace& cf = fw.faces[f];
  const int a = cf.axis;
  const double area = fm.grid.faceArea(a);
  const double mc = fw.carried_velocity[cf.c][a], md = fw.carried_velocity[cf.d][a];
  const double solid_area = 0.5 * (start_area[cf.c][a] + fw.face_solid_area[cf.c][a]);
  const double q =
      fm.centre_rule
          ? 0.5 * area * (fs.pore_volume[cf.c] / vc * mc + fs.pore_volume[cf.d] / vc * md)
          : (area - solid_area) * (0.5 * (mc + md));
  fw.face_advection[f] = q;
  fw.carried_net[cf.c] += q;
  fw.carried_net[cf.d] -= q;
}

// The velocity each cell carries its water at, and the flux the grains carry through each
// internal face (the header above; fw.carried_velocity, fw.face_advection). Serial: a few
// operations per cell, against the solve's hundreds.
void computeCarriedWater(const FluidModel& fm, FluidWorkspace& fw, const FluidState& fs) {
  const CellGrid& g = fm.grid;
  for (const CellRun& run : fw.cell_runs) {
    for (int c = run.begin(g.n[0]); c < run.end(g.n[0]); ++c) {
      fw.carried_velocity[c] = fw.cell_moment[c] / dragSharingVolume(fm, fs.pore_volume[c]);
    }
  }
  const double vc = g.cellVolume();
  std::fill(fw.carried_net.begin(), fw.carried_net.end(), 0.0);
  // The face's solid area at the step's start (a state from before the first pore-volume stage
  // has none: the end's then).
  const std::vector<Vec3>& start_area =
      fs.face_solid_area.size() == fw.face_solid_area.size() ? fs.face_solid_area : fw.face_solid_area;
  // The faces in their order (listed by their lower cell, then axis): the kept cells' + faces.
  // Those are all the faces of each kept cell whose - neighbours are kept too (a shared run's
  // own cells, inside their halo), so such a cell's net is summed as over every face.
  for (const CellRun& run : fw.cell_runs) {
    for (int c = run.begin(g.n[0]); c < run.end(g.n[0]); ++c) {
      for (int a = 0; a < 3; ++a) {
        const std::int32_t f = fw.face_of[2 * a + 1][c];
        if (f >= 0) carryAcross(fm, fw, fs, start_area, vc, f);
      }
    }
  }
}

// The flux the grains carry out of cell c through the open region face f (2a: -a, 2a + 1: +a),
// m^3/s.
inline double boundaryAdvection(const FluidModel& fm, const FluidWorkspace& fw,
                                const FluidState& fs, int c, int f) {
  const CellGrid& g = fm.grid;
  const int a = f / 2;
  const double m = fw.carried_velocity[c][a];
  const double out = (f & 1) ? m : -m;
  const double area = fm.centre_rule ? g.faceArea(a) * (fs.pore_volume[c] / g.cellVolume())
                                     : g.faceArea(a);
  return area * out;
}

// Is cell c (at grid position p) in the layer touching region face f?
inline bool onFace(const CellGrid& g, const Vec3i& p, int f) {
  const int a = f / 2;
  return (f & 1) ? p[a] == g.n[a] - 1 : p[a] == 0;
}

// Applies the flows implied by the pressures u over a time h: internal faces, drained faces.
// Adds the face volumes to the face-flow accumulators (m^3), and the boundary inflow to *inflow.
void applyFlows(const FluidModel& fm, FluidWorkspace& fw, FluidState& fs,
                const Eigen::VectorXd& u, const std::array<double, 6>& u_face, double h,
                double* inflow) {
  const bool advect = fm.grain_advection;
  for (std::size_t f = 0; f < fw.faces.size(); ++f) {
    const CellFace& cf = fw.faces[f];
    double q = h * faceConductance(fm, fw, f) * (u[cf.c] - u[cf.d]);
    if (advect) q += h * fw.face_advection[f];
    fs.water_volume[cf.c] -= q;
    fs.water_volume[cf.d] += q;
    fs.face_flow[cf.axis][cf.c] += q;
  }
  const CellGrid& g = fm.grid;
  const int n = g.count();
  for (int f = 0; f < 6; ++f) {
    if (!boundedFaceOpen(fm, f)) continue;
    const int a = f / 2;
    for (int c = 0; c < n; ++c) {
      if (!onFace(g, g.cell(c), f)) continue;
      double q = h * boundaryConductance(fm, fw, c, f) * (u_face[f] - u[c]);  // into c
      if (advect) q -= h * boundaryAdvection(fm, fw, fs, c, f);
      fs.water_volume[c] += q;
      *inflow += q;
      if (f & 1) {
        fs.face_flow[a][c] -= q;
      } else {
        fs.low_face_flow[a][c] += q;
      }
    }
  }
}

// The water the sources and the inflow faces deliver into cells over [t0, t1] (fw.inflows). An
// inflow face's volume is shared equally among the cells of its layer (their faces are equal).
void collectInflows(const FluidModel& fm, FluidWorkspace& fw, double t0, double t1) {
  const CellGrid& g = fm.grid;
  fw.inflows.clear();
  for (const WaterSource& s : fm.sources) {
    fw.inflows.push_back({g.index(s.cell), false, historyIntegral(s.times, s.rates, t0, t1)});
  }
  for (int f = 0; f < 6; ++f) {
    const FaceBoundary& face = fm.faces[f];
    if (g.periodic[f / 2] || face.condition != FaceCondition::kInflowHistory) continue;
    const int a = f / 2;
    const double share = historyIntegral(face.times, face.values, t0, t1) / (g.count() / g.n[a]);
    for (int c = 0; c < g.count(); ++c) {
      if (onFace(g, g.cell(c), f)) fw.inflows.push_back({c, true, share});
    }
  }
}

// Adds this step's inflows to the cells' water and to the cumulative inflows, and the face
// inflows to the face-flow records (volume rates over h, positive along +a).
void addInflows(const FluidModel& fm, const FluidWorkspace& fw, FluidState& fs, double h) {
  const CellGrid& g = fm.grid;
  std::size_t k = fm.sources.size();  // the face inflows follow the sources, face by face
  for (std::size_t i = 0; i < fw.inflows.size(); ++i) {
    const FluidWorkspace::CellInflow& in = fw.inflows[i];
    fs.water_volume[in.cell] += in.volume;
    (in.through_face ? fs.boundary_inflow : fs.source_inflow) += in.volume;
  }
  for (int f = 0; f < 6; ++f) {
    if (g.periodic[f / 2] || fm.faces[f].condition != FaceCondition::kInflowHistory) continue;
    const int a = f / 2;
    for (int c = 0; c < g.count(); ++c) {
      if (!onFace(g, g.cell(c), f)) continue;
      const double q = fw.inflows[k++].volume / h;  // into c
      if (f & 1) {
        fs.face_flow[a][c] -= q;
      } else {
        fs.low_face_flow[a][c] += q;
      }
    }
  }
}

// Calls f(c) for each cell of tile t, in the solve's order.
template <class F>
inline void forTileCells(const FluidWorkspace& fw, std::int32_t t, F&& f) {
  for (int k = fw.tile_row_at[t]; k < fw.tile_row_at[t + 1]; ++k) {
    const TileRow& row = fw.tile_rows[k];
    for (int c = row.first; c < row.first + row.length; ++c) f(c);
  }
}

// f(std::integral_constant<int, sides>{}) for a tile row's 0 to 4 neighbour rows on one side: the
// loop over a row's cells then has a fixed inner count and is unrolled.
template <class F>
[[gnu::always_inline]] inline void withSideCount(int sides, F&& f) {
  switch (sides) {
    case 0: return f(std::integral_constant<int, 0>{});
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    default: return f(std::integral_constant<int, 4>{});
  }
}

// SSOR relaxation of the preconditioner (1: symmetric Gauss-Seidel). Measured on the 10k bench
// bed: 14.8 iterations a step at 1, 13.0 at 1.2, 12.2 at 1.4 to 1.5, 13.0 at 1.6.
constexpr double kSsorOmega = 1.4;

// The two triangular solves of the preconditioner over one tile, its cells in the solve's order
// (pore_workspace.h: by tiles of cells): row after row, and in a row first the terms from the
// neighbour rows (done already, so the row's cells take them independently), then the chain
// along x. With A = D + L + L^T (L the part before the diagonal in the solve's order, -h T off
// the diagonal) and T = D/omega + L:
//   forward,  y = T^-1 s:    y_c = (s_c + sum_{d earlier} hT_cd y_d) omega/D_c,
//   backward, w = T^-T v:    w_c = (v_c + sum_{d later} hT_cd w_d) omega/D_c.
// In the chain the coupling to the previous cell is taken over D_c/omega first (hT_cd times
// omega/D_c, which needs no value of the chain), so that each cell waits for its predecessor by
// one product and one sum only. The row's ends couple to the neighbour tiles along x, or, where a tile spans a
// periodic x, to each other.
//
// With the iteration's terms (kIteration), forwardSolve takes s = p + (D - 2 D/omega) w, also
// gives q = A w = p + (D - D/omega) w + L w (as T^T w = p), and returns p.(w + y) over the
// tile; without, it takes s = p and returns 0.
template <bool kIteration>
double forwardSolve(const FluidWorkspace& fw, int tile, const double* p, const double* w,
                    double* y, double* q) {
  const double* d_all = fw.diagonal.data();
  const double* dt_all = fw.factor_diagonal.data();
  double pq = 0.0;
  for (int r = fw.tile_row_at[tile]; r < fw.tile_row_at[tile + 1]; ++r) {
    const TileRow& row = fw.tile_rows[r];
    const int b0 = row.first, n = row.length;
    double* yl = y + b0;
    double* ql = q + b0;
    const double* pl = p + b0;
    const double* wl = w + b0;
    const double* d = d_all + b0;
    const double* dt = dt_all + b0;
    // The earlier neighbour rows: their couplings and values (a row is short, a tile's side:
    // one pass over it for all of them).
    std::array<const double*, 4> t{}, yo{}, wo{};
    int sides = 0;
    for (int k = 0; k < 4; ++k) {
      if (row.side[k] != TileRow::kEarlier) continue;
      const int o = fw.neighbour[2 + k][b0];
      t[sides] = fw.coupling[2 + k].data() + b0;
      yo[sides] = y + o;
      wo[sides] = w + o;
      ++sides;
    }
    withSideCount(sides, [&](auto k_sides) __attribute__((always_inline)) {
      for (int i = 0; i < n; ++i) {
        double s = kIteration ? pl[i] + (d[i] - 2.0 * dt[i]) * wl[i] : pl[i];
        double qa = 0.0;  // sum_{d earlier} hT_cd w_d
        for (int j = 0; j < k_sides(); ++j) {
          s += t[j][i] * yo[j][i];
          if constexpr (kIteration) qa += t[j][i] * wo[j][i];
        }
        yl[i] = s;
        if constexpr (kIteration) ql[i] = qa;
      }
    });
    const double* idt = fw.inv_factor_diagonal.data() + b0;
    const double* tl = fw.coupling[0].data() + b0;
    const double* tu = fw.coupling[1].data() + b0;
    const int lo = fw.neighbour[0][b0], hi = fw.neighbour[1][b0 + n - 1];
    const bool lo_in = row.x_lo == TileRow::kEarlier, hi_in = row.x_hi == TileRow::kEarlier;
    yl[0] = yl[0] * idt[0] + (lo_in ? (tl[0] * idt[0]) * y[lo] : 0.0);
    for (int i = 1; i < n - 1; ++i) yl[i] = yl[i] * idt[i] + (tl[i] * idt[i]) * yl[i - 1];
    if (n > 1) {
      const int i = n - 1;  // its + neighbour may be the row's first cell (a periodic x)
      yl[i] = (yl[i] * idt[i] + (hi_in ? (tu[i] * idt[i]) * y[hi] : 0.0)) +
              (tl[i] * idt[i]) * yl[i - 1];
    } else if (hi_in) {
      yl[0] += (tu[0] * idt[0]) * y[hi];
    }
    if constexpr (kIteration) {
      if (lo_in) ql[0] += tl[0] * w[lo];
      if (hi_in) ql[n - 1] += tu[n - 1] * w[hi];
      for (int i = 0; i < n; ++i) {
        const double chain = i > 0 ? tl[i] * wl[i - 1] : 0.0;
        ql[i] = pl[i] + (d[i] - dt[i]) * wl[i] - (ql[i] + chain);
        pq += pl[i] * (wl[i] + yl[i]);
      }
    }
  }
  return pq;
}

// w = T^-T v over a tile, v = p updated in place first: p_c = (D_c/omega) rho_c + beta p_c, or
// without the last p on the first iteration (not even as 0 p: what the workspace held must not
// matter).
void backwardSolve(const FluidWorkspace& fw, int tile, const double* rho, bool first, double beta,
                   double* p, double* w) {
  for (int r = fw.tile_row_at[tile + 1] - 1; r >= fw.tile_row_at[tile]; --r) {
    const TileRow& row = fw.tile_rows[r];
    const int b0 = row.first, n = row.length;
    double* wl = w + b0;
    double* pl = p + b0;
    const double* dt = fw.factor_diagonal.data() + b0;
    const double* rl = rho + b0;
    std::array<const double*, 4> t{}, wo{};
    int sides = 0;
    for (int k = 0; k < 4; ++k) {
      if (row.side[k] != TileRow::kLater) continue;
      t[sides] = fw.coupling[2 + k].data() + b0;
      wo[sides] = w + fw.neighbour[2 + k][b0];
      ++sides;
    }
    withSideCount(sides, [&](auto k_sides) __attribute__((always_inline)) {
      for (int i = 0; i < n; ++i) {
        const double pi = first ? dt[i] * rl[i] : dt[i] * rl[i] + beta * pl[i];
        pl[i] = pi;
        double s = pi;
        for (int j = 0; j < k_sides(); ++j) s += t[j][i] * wo[j][i];
        wl[i] = s;
      }
    });
    const double* idt = fw.inv_factor_diagonal.data() + b0;
    const double* tl = fw.coupling[0].data() + b0;
    const double* tu = fw.coupling[1].data() + b0;
    const int lo = fw.neighbour[0][b0], hi = fw.neighbour[1][b0 + n - 1];
    const bool lo_in = row.x_lo == TileRow::kLater, hi_in = row.x_hi == TileRow::kLater;
    if (n == 1) {
      wl[0] = wl[0] * idt[0] + (lo_in ? (tl[0] * idt[0]) * w[lo] : 0.0) +
              (hi_in ? (tu[0] * idt[0]) * w[hi] : 0.0);
      continue;
    }
    wl[n - 1] = wl[n - 1] * idt[n - 1] + (hi_in ? (tu[n - 1] * idt[n - 1]) * w[hi] : 0.0);
    for (int i = n - 2; i > 0; --i) wl[i] = wl[i] * idt[i] + (tu[i] * idt[i]) * wl[i + 1];
    // Its - neighbour may be the row's last cell (a periodic x).
    wl[0] = (wl[0] * idt[0] + (lo_in ? (tl[0] * idt[0]) * w[lo] : 0.0)) + (tu[0] * idt[0]) * wl[1];
  }
}

// The sum over every tile of the processes sharing the solve (one process: its own), exactly
// (exact_sum.h), and the largest mismatch m: the same on every process, whichever solved what.
double sumTiles(const std::vector<std::int32_t>& tiles, const std::vector<double>& part,
                double& m, Exchange* exchange) {
  ExactSum s;
  for (std::int32_t t : tiles) s.add(part[t]);
  if (exchange != nullptr) exchange->sumSolve(s, m);
  return s.value();
}

// Runs f(t) for each tile t of `tiles` (in the solve's order) colour by colour, forward or
// backward; in a shared solve, after(colour) after each colour (which sends what the next
// colours read).
template <class F, class After>
void byColour(const FluidWorkspace& fw, const std::vector<std::int32_t>& tiles, bool backward,
              Exchange* exchange, F&& f, After&& after) {
  const int n = static_cast<int>(tiles.size());
  if (exchange == nullptr) {
    if (backward) {
      for (int k = n - 1; k >= 0; --k) f(tiles[k]);
    } else {
      for (int k = 0; k < n; ++k) f(tiles[k]);
    }
    return;
  }
  int k = backward ? n - 1 : 0;
  for (int j = 0; j < fw.n_colours; ++j) {
    const int colour = backward ? fw.n_colours - 1 - j : j;
    for (; backward ? k >= 0 : k < n; backward ? --k : ++k) {
      if (fw.tile_colour[tiles[k]] != colour) break;
      f(tiles[k]);
    }
    after(colour);
  }
}

// A forward sweep's border messages: after each colour but the last, that colour's border
// values of v (no tile reads the last colour's: a forward sweep reads the earlier colours').
inline auto forwardBorders(const FluidWorkspace& fw, Exchange* exchange, double* v) {
  return [&fw, exchange, v](int colour) {
    if (colour + 1 < fw.n_colours) exchange->shareSolveBorder(v, nullptr, colour);
  };
}

// Conjugate gradients for A u = b from the last pressure, in fw.solution, over `tiles` (this
// process's, in the solve's order); returns the iterations, and sets fw.last_solve_capped where
// it stopped at the most it may take short of the tolerance.
// Serial within a process: an iteration is a few microseconds of work, less than what the
// barriers between two threads would cost. Stops when max_c |r_c| E_w/PV_c <= tolerance, r the
// residual b - A u.
//
// Preconditioner: symmetric successive over-relaxation (SSOR), M = T (D/omega)^-1 T^T with
// T = D/omega + L, the cells in the solve's order: by tiles of cells, the tiles red and black
// (pore_workspace.h). A tile's sweep needs only the tiles of the other colours, so processes
// solving different tiles (Exchange::solveTiles) go colour by colour and compute what one
// process does; the dot products are per tile, added exactly. Iterations a step over the first
// 300 steps of the bench beds (10k: 10 x 10 x 13 cells; 100k: 50 x 20 x 13): in plain index
// order 13.3 and 16.4; by tiles of 8, red and black, 14.0 and 17.7 (17.5 with the odd tile
// counts across the periodic x and y given colours of their own, eight in all: fourteen border
// messages an iteration, not two, on two ranks); by tiles of 8 in eight
// colours (per axis the index mod 2) 13.3 and 16.7, but with four times the messages; by tiles
// of 4 in eight colours 13.5 and 18.1, the stage 1.5 times as long (shorter chains); the tiles
// solved alone (block Jacobi) 21.9 and 28.8. (In index order, against 15 with symmetric
// Gauss-Seidel and 39 with Jacobi on the 10k bed; a coarse correction on the layers of cells cut
// that to 12.5 but let a settled column keep rocking: the test of it did not come to rest;
// incomplete Cholesky took 14, modified incomplete Cholesky 13 to 18.)
//
// Eisenstat's trick (Eisenstat 1981, SIAM J. Sci. Stat. Comput. 2:1) saves the product with A:
// CG runs on T^-1 A T^-T (scaled by D/omega), and since A = T + T^T + (D - 2 D/omega),
//   T^-1 A T^-T v = w + T^-1 (v + (D - 2 D/omega) w),   w = T^-T v,
// one backward and one forward solve per iteration. In the original unknowns it is the same
// preconditioned CG: with rho = T^-1 r, the direction in u is w, r.M^-1 r = sum (D/omega) rho^2,
// and A w = p + (D - D/omega) w + L w comes from the forward solve; the residual r is updated
// with it as in plain CG, and the tolerance is checked on r.
int solvePressure(const FluidModel& fm, FluidWorkspace& fw,
                  const std::vector<std::int32_t>& tiles, Exchange* exchange) {
  const double* b = fw.rhs.data();
  const double* d = fw.diagonal.data();
  const double* dt = fw.factor_diagonal.data();
  const double* scale = fw.mismatch_scale.data();
  double* x = fw.solution.data();
  double* r = fw.residual.data();
  double* rho = fw.solved_residual.data();
  double* p = fw.direction.data();
  double* q = fw.product.data();
  double* w = fw.back_solved.data();
  double* y = fw.forward_solved.data();
  double m = 0.0;  // max mismatch of the residual
  for (std::int32_t t : tiles) {
    forTileCells(fw, t, [&](int c) {
      double ax = d[c] * x[c];
      for (int k = 0; k < 6; ++k) ax -= fw.coupling[k][c] * x[fw.neighbour[k][c]];
      r[c] = b[c] - ax;
      m = std::max(m, std::fabs(r[c]) * scale[c]);
    });
  }
  byColour(fw, tiles, false, exchange, [&](std::int32_t t) {
    forwardSolve<false>(fw, t, r, nullptr, rho, nullptr);
    double rr_t = 0.0;
    for (int k = fw.tile_row_at[t]; k < fw.tile_row_at[t + 1]; ++k) {
      const int c0 = fw.tile_rows[k].first, c1 = c0 + fw.tile_rows[k].length;
      for (int c = c0; c < c1; ++c) rr_t += dt[c] * rho[c] * rho[c];
    }
    fw.tile_rr[t] = rr_t;
  }, forwardBorders(fw, exchange, rho));
  double rr = sumTiles(tiles, fw.tile_rr, m, exchange);  // r.M^-1 r
  double rr_last = 0.0;
  for (int it = 0;; ++it) {
    if (!(m > fm.solver_tolerance) || it >= fm.solver_max_iterations) {
      fw.last_solve_capped = m > fm.solver_tolerance;
      return it;
    }
    const double beta = it == 0 ? 0.0 : rr / rr_last;
    // The backward sweep sends each colour's border values of w for the colours before it,
    // but colour 0's: the forward sweep's colour 0 reads no other tile (its earlier neighbours
    // are its own rows), so those go with its y, one message for both.
    byColour(
        fw, tiles, true, exchange,
        [&](std::int32_t t) { backwardSolve(fw, t, rho, it == 0, beta, p, w); },
        [&](int colour) {
          if (colour > 0) exchange->shareSolveBorder(w, nullptr, colour);
        });
    byColour(
        fw, tiles, false, exchange,
        [&](std::int32_t t) { fw.tile_pq[t] = forwardSolve<true>(fw, t, p, w, y, q); },
        [&, borders = forwardBorders(fw, exchange, y)](int colour) {
          if (colour == 0) {
            exchange->shareSolveBorder(w, y, 0);
          } else {
            borders(colour);
          }
        });
    double no_max = 0.0;
    const double pq = sumTiles(tiles, fw.tile_pq, no_max, exchange);
    if (!(pq > 0.0)) {  // (the residual is zero, or not finite: the run's blow-up check says)
      fw.last_solve_capped = false;
      return it;
    }
    const double alpha = rr / pq;
    rr_last = rr;
    m = 0.0;
    // (Rows by hand, the sums in locals of the loop: kept in registers.)
    for (std::int32_t t : tiles) {
      double rr_t = 0.0, m_t = 0.0;
      for (int k = fw.tile_row_at[t]; k < fw.tile_row_at[t + 1]; ++k) {
        const int c0 = fw.tile_rows[k].first, c1 = c0 + fw.tile_rows[k].length;
        for (int c = c0; c < c1; ++c) {
          x[c] += alpha * w[c];
          rho[c] -= alpha * (w[c] + y[c]);
          r[c] -= alpha * q[c];
          m_t = std::max(m_t, std::fabs(r[c]) * scale[c]);
          rr_t += dt[c] * rho[c] * rho[c];
        }
      }
      m = std::max(m, m_t);
      fw.tile_rr[t] = rr_t;
    }
    rr = sumTiles(tiles, fw.tile_rr, m, exchange);
  }
}

// One backward-Euler step in one parallel region: the matrix and right-hand side row by row, the
// solve (serial), then the flows and the new pressures cell by cell, tile by tile of the solve
// (a shared run: this process's tiles, and then every cell's results from the process that
// solved it). Rows write their own slots; the one sum over cells (boundary inflow) is taken per
// tile and the tiles' added exactly, so nothing depends on the thread or process count.
void implicitStep(const FluidModel& fm, int n_threads, FluidWorkspace& fw, FluidState& fs,
                  double t0, double t1, double* inflow, Exchange* exchange) {
  const double h = t1 - t0;
  const CellGrid& g = fm.grid;
  const int n = g.count();
  // A shared solve's messages go from the main thread only (MPI_THREAD_FUNNELED), which a
  // team's `single` need not be.
  if (exchange != nullptr) n_threads = 1;
  std::array<double, 6> u_face{};
  for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], t1);
  unsigned open = 0;  // bit f: region face f drained or prescribed
  for (int f = 0; f < 6; ++f) open |= (boundedFaceOpen(fm, f) ? 1u : 0u) << f;
  const double* x = fw.solution.data();
  const std::vector<std::int32_t>& tiles =
      exchange != nullptr ? exchange->solveTiles() : fw.all_tiles;
  const int n_tiles = static_cast<int>(tiles.size());
  int iterations = 0;

  const bool advect = fm.grain_advection;
  // The water the grains carry out of cell c over the step through an open region face f, m^3
  // (through the internal faces: h fw.carried_net[c] in all).
  const auto carried_out = [&](int c, int f) { return h * boundaryAdvection(fm, fw, fs, c, f); };

#pragma omp parallel num_threads(n_threads)
  {
#pragma omp single
    if (advect) computeCarriedWater(fm, fw, fs);
    // Matrix and right-hand side, row by row. A face's h T is computed alike in both its cells'
    // rows (the same operations on the same numbers), so the matrix is symmetric bit for bit.
#pragma omp for schedule(static)
    for (int k = 0; k < n_tiles; ++k) forTileCells(fw, tiles[k], [&](int c) {
      double diag = fs.pore_volume[c] / fm.bulk_modulus;
      double rhs = fs.water_volume[c] - fs.pore_volume[c];
      const unsigned on = fw.on_region_face[c] & open;
      for (int f = 0; f < 6; ++f) {
        if (!((on >> f) & 1u)) continue;
        const double t = h * boundaryConductance(fm, fw, c, f);
        diag += t;
        rhs += t * u_face[f];
        if (advect) rhs -= carried_out(c, f);
      }
      for (int k = 0; k < 6; ++k) {
        const std::int32_t f = fw.face_of[k][c];
        const double t = f < 0 ? 0.0 : h * faceConductance(fm, fw, f);
        fw.coupling[k][c] = t;
        diag += t;
      }
      if (advect) rhs -= h * fw.carried_net[c];
      const double dt = diag / kSsorOmega;
      const double idt = 1.0 / dt;
      fw.diagonal[c] = diag;
      fw.factor_diagonal[c] = dt;
      fw.inv_factor_diagonal[c] = idt;
      fw.mismatch_scale[c] = fm.bulk_modulus / fs.pore_volume[c];
      fw.rhs[c] = rhs;
    });
#pragma omp single
    {
      collectInflows(fm, fw, t0, t1);
      for (const FluidWorkspace::CellInflow& in : fw.inflows) fw.rhs[in.cell] += in.volume;
      // From the last pressures, every cell's (the border's read by the residual).
      fw.solution = Eigen::Map<const Eigen::VectorXd>(fs.pressure.data(), n);
      iterations = solvePressure(fm, fw, tiles, exchange);
      // The flows read the solution beside this process's tiles.
      if (exchange != nullptr) {
        exchange->shareSolveBorder(fw.solution.data(), nullptr, Exchange::kAllColours);
      }
    }

    // The flows from the solution and the new pressures, cell by cell. A face's volume is
    // computed in both its cells' rows, from each as h T (u_self - u_other): the two are exact
    // negatives, taken from one cell and given to the other (water is conserved exactly). A cell
    // sums its faces' volumes first and adds them to W once: one rounding of W a step, not one
    // per face.
#pragma omp for schedule(static)
    for (int k = 0; k < n_tiles; ++k) {
      double in_k = 0.0;
      forTileCells(fw, tiles[k], [&](int c) {
        double net = 0.0;                   // into c, m^3
        std::array<double, 3> up{}, low{};  // through the + and - faces, m^3
        for (int dir = 0; dir < 6; ++dir) {
          const double v = fw.coupling[dir][c] * (x[c] - x[fw.neighbour[dir][c]]);  // out of c
          net -= v;
          if (dir & 1) up[dir / 2] = v;
        }
        if (advect) {
          net -= h * fw.carried_net[c];
          for (int a = 0; a < 3; ++a) {
            const std::int32_t f = fw.face_of[2 * a + 1][c];
            if (f >= 0) up[a] += h * fw.face_advection[f];
          }
        }
        const unsigned on = fw.on_region_face[c] & open;
        for (int f = 0; f < 6; ++f) {
          if (!((on >> f) & 1u)) continue;
          double v = h * boundaryConductance(fm, fw, c, f) * (u_face[f] - x[c]);  // into c
          if (advect) v -= carried_out(c, f);
          net += v;
          in_k += v;
          if (f & 1) {
            up[f / 2] -= v;
          } else {
            low[f / 2] += v;
          }
        }
        const double w = fs.water_volume[c] + net;
        fs.water_volume[c] = w;
        fs.pressure[c] = derivedPressure(fm.bulk_modulus, w, fs.pore_volume[c]);
        for (int a = 0; a < 3; ++a) {
          fs.face_flow[a][c] = up[a] / h;
          fs.low_face_flow[a][c] = low[a] / h;
        }
      });
      fw.tile_inflow[tiles[k]] = in_k;
    }
#pragma omp single
    {
      double no_max = 0.0;
      *inflow += sumTiles(tiles, fw.tile_inflow, no_max, exchange);
      if (exchange != nullptr) exchange->shareWater(fs);
      addInflows(fm, fw, fs, h);
      for (const FluidWorkspace::CellInflow& in : fw.inflows) {
        const int c = in.cell;
        fs.pressure[c] = derivedPressure(fm.bulk_modulus, fs.water_volume[c], fs.pore_volume[c]);
      }
    }
  }
  fw.last_iterations = iterations;
  fw.total_iterations += iterations;
  if (fw.last_solve_capped) ++fw.capped_steps;
}

void explicitStep(const FluidModel& fm, FluidWorkspace& fw, FluidState& fs, double t0, double t1,
                  double* inflow) {
  const double h = t1 - t0;
  const CellGrid& g = fm.grid;
  const int n = g.count();
  // Gershgorin bound of the largest rate, per cell: (2 sum T + sum T_b) E_w / PV.
  Eigen::VectorXd& rate = fw.product;
  rate.setZero();
  for (std::size_t f = 0; f < fw.faces.size(); ++f) {
    const double t = faceConductance(fm, fw, f);
    rate[fw.faces[f].c] += 2.0 * t;
    rate[fw.faces[f].d] += 2.0 * t;
  }
  for (int f = 0; f < 6; ++f) {
    if (!boundedFaceOpen(fm, f)) continue;
    for (int c = 0; c < n; ++c) {
      if (onFace(g, g.cell(c), f)) rate[c] += boundaryConductance(fm, fw, c, f);
    }
  }
  double lambda = 0.0;
  for (int c = 0; c < n; ++c) {
    lambda = std::max(lambda, rate[c] * fm.bulk_modulus / fs.pore_volume[c]);
  }
  const double h_max = fm.explicit_safety * 2.0 / lambda;
  const int n_sub = lambda > 0.0 ? std::max(1, static_cast<int>(std::ceil(h / h_max))) : 1;
  const double hs = h / n_sub;

  if (fm.grain_advection) computeCarriedWater(fm, fw, fs);
  Eigen::VectorXd& u = fw.solution;
  std::array<double, 6> u_face{};
  for (int s = 0; s < n_sub; ++s) {
    const double ta = t0 + s * hs;
    const double tb = s + 1 == n_sub ? t1 : t0 + (s + 1) * hs;
    for (int c = 0; c < n; ++c) {
      u[c] = derivedPressure(fm.bulk_modulus, fs.water_volume[c], fs.pore_volume[c]);
    }
    for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], ta);
    applyFlows(fm, fw, fs, u, u_face, tb - ta, inflow);
    collectInflows(fm, fw, ta, tb);
    addInflows(fm, fw, fs, 1.0);  // face flows as volumes here, turned into rates below
  }
  fw.last_iterations = n_sub;
  fw.total_iterations += n_sub;
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < n; ++c) {
      fs.face_flow[a][c] /= h;
      fs.low_face_flow[a][c] /= h;
    }
  }
}

}  // namespace

namespace {

// Where the tiles along axis a begin (and, last, the axis's end): every kTileEdge cells from
// the grid's origin, the last tile shorter; across a periodic axis an odd number of them (three
// or more) has its last two made one, so that red and black alternate across the seam too.
std::vector<int> tileStarts(const CellGrid& g, int a) {
  std::vector<int> starts;
  for (int i = 0; i < g.n[a]; i += kTileEdge) starts.push_back(i);
  if (g.periodic[a] && starts.size() >= 3 && starts.size() % 2 == 1) starts.pop_back();
  starts.push_back(g.n[a]);
  return starts;
}

}  // namespace

std::vector<CellBox> pressureTiles(const CellGrid& g) {
  const std::array<std::vector<int>, 3> starts = {tileStarts(g, 0), tileStarts(g, 1),
                                                  tileStarts(g, 2)};
  std::vector<CellBox> tiles;
  for (std::size_t k = 0; k + 1 < starts[2].size(); ++k) {
    for (std::size_t j = 0; j + 1 < starts[1].size(); ++j) {
      for (std::size_t i = 0; i + 1 < starts[0].size(); ++i) {
        CellBox b;
        b.lo = Vec3i(starts[0][i], starts[1][j], starts[2][k]);
        b.hi = Vec3i(starts[0][i + 1], starts[1][j + 1], starts[2][k + 1]);
        tiles.push_back(b);
      }
    }
  }
  return tiles;
}

std::vector<int> pressureTileColours(const CellGrid& g) {
  // Red and black by the parity of the tile's indices (pressureTiles gives a periodic axis an
  // even number of tiles, or one, whose sweep reaches across the seam within itself), in the
  // order of pressureTiles.
  std::array<int, 3> count{};
  for (int a = 0; a < 3; ++a) count[a] = static_cast<int>(tileStarts(g, a).size()) - 1;
  std::vector<int> colour;
  for (int k = 0; k < count[2]; ++k) {
    for (int j = 0; j < count[1]; ++j) {
      for (int i = 0; i < count[0]; ++i) colour.push_back((i + j + k) % 2);
    }
  }
  return colour;
}

namespace {

// The tiles' rows (pore_workspace.h: TileRow) and the solve's order, from the stencil's
// neighbours (fw.neighbour, fw.face_of: a periodic axis wraps).
void listTileRows(const CellGrid& g, FluidWorkspace& fw) {
  fw.tiles = pressureTiles(g);
  fw.tile_colour.clear();
  for (int c : pressureTileColours(g)) fw.tile_colour.push_back(c);
  fw.n_colours = 0;
  for (int c : fw.tile_colour) fw.n_colours = std::max(fw.n_colours, c + 1);
  const auto n_tiles = static_cast<std::int32_t>(fw.tiles.size());
  std::vector<std::int32_t> tile_of(g.count());
  for (std::int32_t t = 0; t < n_tiles; ++t) {
    const CellBox& b = fw.tiles[t];
    for (int z = b.lo.z(); z < b.hi.z(); ++z) {
      for (int y = b.lo.y(); y < b.hi.y(); ++y) {
        for (int x = b.lo.x(); x < b.hi.x(); ++x) tile_of[g.index(Vec3i(x, y, z))] = t;
      }
    }
  }
  // Where neighbour o of cell c (direction k) comes in the solve's order: colour, tile, then
  // the tile's cells z, y, x (positions relative to the box; a periodic wrap within a tile
  // compares by them too).
  const auto kind = [&](int c, int k) {
    if (fw.face_of[k][c] < 0) return TileRow::kNone;
    const int o = fw.neighbour[k][c];
    const int tc = tile_of[c], to = tile_of[o];
    if (tc != to) {
      return fw.tile_colour[to] < fw.tile_colour[tc] ? TileRow::kEarlier : TileRow::kLater;
    }
    const Vec3i pc = g.cell(c), po = g.cell(o);
    const auto key = [](const Vec3i& p) { return std::array<int, 3>{p.z(), p.y(), p.x()}; };
    return key(po) < key(pc) ? TileRow::kEarlier : TileRow::kLater;
  };
  fw.tile_rows.clear();
  fw.tile_row_at.assign(1, 0);
  for (std::int32_t t = 0; t < n_tiles; ++t) {
    const CellBox& b = fw.tiles[t];
    for (int z = b.lo.z(); z < b.hi.z(); ++z) {
      for (int y = b.lo.y(); y < b.hi.y(); ++y) {
        TileRow row;
        row.first = g.index(Vec3i(b.lo.x(), y, z));
        row.length = b.hi.x() - b.lo.x();
        for (int k = 0; k < 4; ++k) row.side[k] = kind(row.first, 2 + k);
        row.x_lo = kind(row.first, 0);
        row.x_hi = kind(row.first + row.length - 1, 1);
        fw.tile_rows.push_back(row);
      }
    }
    fw.tile_row_at.push_back(static_cast<std::int32_t>(fw.tile_rows.size()));
  }
  fw.all_tiles = solveOrder(fw.tile_colour, nullptr);
  fw.tile_pq.assign(n_tiles, 0.0);
  fw.tile_rr.assign(n_tiles, 0.0);
  fw.tile_inflow.assign(n_tiles, 0.0);
}

}  // namespace

std::vector<std::int32_t> solveOrder(const std::vector<std::int32_t>& colour,
                                     const std::vector<std::uint8_t>* mine) {
  std::vector<std::int32_t> order;
  for (std::size_t t = 0; t < colour.size(); ++t) {
    if (mine == nullptr || (*mine)[t] != 0) order.push_back(static_cast<std::int32_t>(t));
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::int32_t a, std::int32_t b) { return colour[a] < colour[b]; });
  return order;
}

// The kept cells (all, without a list) as runs along x of at most kCellBlock cells.
void listCellRuns(const CellGrid& g, const std::vector<std::int32_t>& kept, FluidWorkspace& fw) {
  fw.cell_runs.clear();
  fw.runs_kept_count = kept.size();
  const auto add = [&](int c) {
    const int row = c / g.n[0], x = c - row * g.n[0];
    if (!fw.cell_runs.empty()) {
      CellRun& last = fw.cell_runs.back();
      if (last.row == row && last.x1 == x && last.x1 - last.x0 < kCellBlock) {
        ++last.x1;
        return;
      }
    }
    fw.cell_runs.push_back({row, x, x + 1});
  };
  if (kept.empty()) {
    for (int c = 0; c < g.count(); ++c) add(c);
  } else {
    for (std::int32_t c : kept) add(c);
  }
  const int n_rows = g.n[1] * g.n[2];
  fw.row_run_at.assign(n_rows + 1, 0);
  for (const CellRun& run : fw.cell_runs) ++fw.row_run_at[run.row + 1];
  for (int r = 0; r < n_rows; ++r) fw.row_run_at[r + 1] += fw.row_run_at[r];
}

void prepareFluidWorkspace(const Model& model, const State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  const CellGrid& g = fm.grid;
  FluidWorkspace& fw = ws.fluid;
  const bool same_grid = fw.built && fw.grid_n == g.n && fw.grid_origin == g.origin &&
                         fw.grid_width == g.width && fw.centre_rule == fm.centre_rule;
  if (same_grid && fw.runs_kept_count != ws.kept_cells.size()) listCellRuns(g, ws.kept_cells, fw);
  if (same_grid && fw.pieces.size() == state.size()) return;
  const auto sizePerParticle = [&] {
    fw.pieces.assign(state.size(), SpherePieces{});
    fw.piece_mask.assign(state.size(), 0);
    fw.passing_on.assign(state.size(), 0);
    fw.moved_fraction.assign(state.size(), 0.0);
  };
  if (same_grid) {
    // Other particles (one process's part of a shared run, dealt anew): only their arrays.
    sizePerParticle();
    return;
  }
  fw = FluidWorkspace{};
  fw.grid_n = g.n;
  fw.grid_origin = g.origin;
  fw.grid_width = g.width;
  fw.centre_rule = fm.centre_rule;
  const int n = g.count();
  sizePerParticle();
  fw.cell_content.assign(n, Eigen::Vector4d::Zero());
  fw.face_solid_area.assign(n, Vec3::Zero());
  fw.cell_moment.assign(n, Vec3::Zero());
  fw.carried_velocity.assign(n, Vec3::Zero());
  fw.carried_net.assign(n, 0.0);
  fw.cell_permeability_factor.assign(n, 1.0);
  fw.force_factor.assign(n, Vec3::Zero());
  fw.factor_pressure.assign(n, Eigen::Vector4d::Zero());
  fw.gradient.assign(n, Vec3::Zero());

  // Internal faces: each cell to its + neighbour (wrapping on periodic axes of two or more cells),
  // and the stencil's neighbours through them.
  for (int k = 0; k < 6; ++k) {
    fw.neighbour[k].resize(n);
    for (int c = 0; c < n; ++c) fw.neighbour[k][c] = c;
    fw.face_of[k].assign(n, -1);
    fw.coupling[k].setZero(n);
  }
  for (int c = 0; c < n; ++c) {
    const Vec3i p = g.cell(c);
    for (int a = 0; a < 3; ++a) {
      Vec3i q = p;
      q[a] += 1;
      if (q[a] == g.n[a]) {
        if (!g.periodic[a] || g.n[a] < 2) continue;
        q[a] = 0;
      }
      CellFace cf;
      cf.c = c;
      cf.d = g.index(q);
      cf.axis = a;
      const auto f = static_cast<std::int32_t>(fw.faces.size());
      fw.faces.push_back(cf);
      fw.face_conductance.push_back(g.faceArea(a) / g.width[a]);
      fw.face_advection.push_back(0.0);
      fw.neighbour[2 * a + 1][cf.c] = cf.d;
      fw.face_of[2 * a + 1][cf.c] = f;
      fw.neighbour[2 * a][cf.d] = cf.c;
      fw.face_of[2 * a][cf.d] = f;
    }
  }
  listTileRows(g, fw);
  listCellRuns(g, ws.kept_cells, fw);
  // Drained faces: the face pressure acts half a cell from the centre.
  fw.boundary_conductance.assign(6 * static_cast<std::size_t>(n), 0.0);
  fw.on_region_face.assign(n, 0);
  for (int c = 0; c < n; ++c) {
    const Vec3i p = g.cell(c);
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      if (g.periodic[a] || !onFace(g, p, f)) continue;
      fw.boundary_conductance[6 * c + f] = g.faceArea(a) / (0.5 * g.width[a]);
      fw.on_region_face[c] |= static_cast<std::uint8_t>(1u << f);
    }
  }
  for (Eigen::VectorXd* v :
       {&fw.diagonal, &fw.factor_diagonal, &fw.inv_factor_diagonal, &fw.rhs, &fw.solution,
        &fw.residual, &fw.solved_residual, &fw.direction, &fw.product, &fw.back_solved,
        &fw.forward_solved, &fw.mismatch_scale}) {
    v->setZero(n);
  }
  fw.built = true;
}

void updatePorePressure(const Model& model, State& state, Workspace& ws) {
  updatePorePressure(model, state, ws, threadCount(model));
}

void updatePorePressure(const Model& model, State& state, Workspace& ws, int n_threads,
                        Exchange* exchange) {
  const FluidModel& fm = model.fluid;
  FluidState& fs = state.fluid;
  FluidWorkspace& fw = ws.fluid;
  prepareFluidWorkspace(model, state, ws);
  const int n = fm.grid.count();
  const double t0 = fs.time, t1 = state.time;
  if (t1 > t0) {
    const double gamma_w = waterUnitWeight(model);
    for (int a = 0; a < 3; ++a) fw.mobility[a] = fm.permeability[a] / gamma_w;
    if (fm.kozeny_carman) {
      const int n_runs = static_cast<int>(fw.cell_runs.size());
#pragma omp parallel for schedule(static) num_threads(n_threads)
      for (int k = 0; k < n_runs; ++k) {
        const CellRun& run = fw.cell_runs[k];
        for (int c = run.begin(fm.grid.n[0]); c < run.end(fm.grid.n[0]); ++c) {
          fw.cell_permeability_factor[c] = permeabilityFactor(fm, cellPorosity(fm, fs, c));
        }
      }
    }
    fs.time = t1;
    if (fm.scheme == FluidModel::Scheme::kImplicit) {
      // Writes every face flow, and derives the pressures itself.
      implicitStep(fm, n_threads, fw, fs, t0, t1, &fs.boundary_inflow, exchange);
    } else {
      for (int a = 0; a < 3; ++a) {
        std::fill(fs.face_flow[a].begin(), fs.face_flow[a].end(), 0.0);
        std::fill(fs.low_face_flow[a].begin(), fs.low_face_flow[a].end(), 0.0);
      }
      explicitStep(fm, fw, fs, t0, t1, &fs.boundary_inflow);
    }
  }
  if (t1 <= t0 || fm.scheme != FluidModel::Scheme::kImplicit) {
    for (int c = 0; c < n; ++c) {
      fs.pressure[c] = derivedPressure(fm.bulk_modulus, fs.water_volume[c], fs.pore_volume[c]);
    }
  }
  // The next step's start (kept in the state, so that a resumed run carries the same water).
  fs.face_solid_area = fw.face_solid_area;
}

}  // namespace qs::core
