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
// solved by conjugate gradients from the last pressure (symmetric Gauss-Seidel preconditioned,
// see solvePressure). The flows are then
// taken from the solution and applied to W face by face (each face adds to one cell what it takes
// from the other), and u is derived from W again: the solver's tolerance only decides how close
// that u is to the solver's (to max |residual_c| E_w/PV_c), never whether water is conserved.
//
// The seed's explicit update is the same with u taken at the start of each sub-step; it is stable
// while h_sub * max_c (2 sum_d T + sum_b 2T)/(PV_c/E_w) <= 2 (Gershgorin), so the step is split
// into that many sub-steps automatically.
#include <algorithm>
#include <cmath>

#include "core/parallel.h"
#include "core/pore_water.h"

namespace qs::core {

namespace {

// Faces of the region: 2a is the - face of axis a, 2a + 1 the + face.
inline bool boundedFaceOpen(const FluidModel& fm, int f) {
  return !fm.grid.periodic[f / 2] && fm.faces[f].condition != FaceCondition::kClosed;
}

// Volume a source delivers over [t0, t1], m^3.
inline double sourceVolume(const WaterSource& s, double t0, double t1) {
  const double a = std::max(t0, s.t_start), b = std::min(t1, s.t_end);
  return b > a ? s.rate * (b - a) : 0.0;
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
  for (std::size_t f = 0; f < fw.faces.size(); ++f) {
    const CellFace& cf = fw.faces[f];
    const double q = h * faceConductance(fm, fw, f) * (u[cf.c] - u[cf.d]);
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
      const double q = h * boundaryConductance(fm, fw, c, f) * (u_face[f] - u[c]);  // into c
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

void addSources(const FluidModel& fm, FluidState& fs, double t0, double t1) {
  for (const WaterSource& s : fm.sources) {
    const double v = sourceVolume(s, t0, t1);
    fs.water_volume[fm.grid.index(s.cell)] += v;
    fs.source_inflow += v;
  }
}

// Sum of per-chunk partial sums, in chunk order (pore_workspace.h).
inline double chunkSum(const std::array<double, kSumChunks>& part) {
  double s = 0.0;
  for (double v : part) s += v;
  return s;
}

inline int rowChunkBegin(int n, int k) {
  return static_cast<int>(chunkBegin(static_cast<std::size_t>(n), k));
}

// Conjugate gradients for A u = b from the last pressure, in fw.solution; returns the iterations.
// Serial: an iteration is a few microseconds of work, less than what the barriers between two
// threads would cost. Stops when max_c |r_c| E_w/PV_c <= tolerance.
//
// Preconditioner: symmetric Gauss-Seidel, z = (D + L^T)^-1 D (D + L)^-1 r with D, L the diagonal
// and lower part of A (about 15 iterations a step for the 10k bench bed, against 39 with Jacobi;
// each costs about two of Jacobi's). (A coarse correction on the layers of cells cut that to 12.5
// but let a settled column keep rocking: the test of it no longer came to rest.)
int solvePressure(const FluidModel& fm, FluidWorkspace& fw) {
  const int n = static_cast<int>(fw.rhs.size());
  const int* outer = fw.matrix.outerIndexPtr();
  const int* inner = fw.matrix.innerIndexPtr();
  const double* val = fw.matrix.valuePtr();
  const std::int32_t* diag_at = fw.diagonal_at.data();
  const double* b = fw.rhs.data();
  const double* inv_diag = fw.inv_diagonal.data();
  const double* scale = fw.mismatch_scale.data();
  double* x = fw.solution.data();
  double* r = fw.residual.data();
  double* z = fw.preconditioned.data();
  double* p = fw.direction.data();
  double* q = fw.product.data();
  double m = 0.0;  // max mismatch of the residual
  for (int c = 0; c < n; ++c) {
    double ax = 0.0;
    for (int j = outer[c]; j < outer[c + 1]; ++j) ax += val[j] * x[inner[j]];
    r[c] = b[c] - ax;
    m = std::max(m, std::fabs(r[c]) * scale[c]);
  }
  double rz = 0.0;
  for (int it = 0;; ++it) {
    if (!(m > fm.solver_tolerance) || it >= fm.solver_max_iterations) return it;
    // z = M^-1 r: forward sweep, then backward sweep (with r.z).
    for (int c = 0; c < n; ++c) {
      double s = r[c];
      for (int j = outer[c]; j < diag_at[c]; ++j) s -= val[j] * z[inner[j]];
      z[c] = s * inv_diag[c];
    }
    double rz_new = 0.0;
    for (int c = n - 1; c >= 0; --c) {
      double s = 0.0;
      for (int j = diag_at[c] + 1; j < outer[c + 1]; ++j) s += val[j] * z[inner[j]];
      z[c] -= inv_diag[c] * s;
      rz_new += r[c] * z[c];
    }
    const double beta = it == 0 ? 0.0 : rz_new / rz;
    rz = rz_new;
    if (it == 0) {
      for (int c = 0; c < n; ++c) p[c] = z[c];
    } else {
      for (int c = 0; c < n; ++c) p[c] = z[c] + beta * p[c];
    }
    // q = A p, and the step.
    double pq = 0.0;
    for (int c = 0; c < n; ++c) {
      double s = 0.0;
      for (int j = outer[c]; j < outer[c + 1]; ++j) s += val[j] * p[inner[j]];
      q[c] = s;
      pq += p[c] * s;
    }
    if (!(pq > 0.0)) return it;
    const double alpha = rz / pq;
    m = 0.0;
    for (int c = 0; c < n; ++c) {
      x[c] += alpha * p[c];
      r[c] -= alpha * q[c];
      m = std::max(m, std::fabs(r[c]) * scale[c]);
    }
  }
}

// One backward-Euler step in one parallel region: the matrix and right-hand side row by row, the
// solve (serial), then the flows and the new pressures cell by cell. Rows write their own slots;
// the one sum over cells (boundary inflow) is taken per fixed chunk of rows and the chunks added
// in order, so nothing depends on the thread count.
void implicitStep(const FluidModel& fm, int n_threads, FluidWorkspace& fw, FluidState& fs,
                  double t0, double t1, double* inflow) {
  const double h = t1 - t0;
  const CellGrid& g = fm.grid;
  const int n = g.count();
  std::array<double, 6> u_face{};
  for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], t1);
  unsigned open = 0;  // bit f: region face f drained or prescribed
  for (int f = 0; f < 6; ++f) open |= (boundedFaceOpen(fm, f) ? 1u : 0u) << f;
  const int* outer = fw.matrix.outerIndexPtr();
  double* val = fw.matrix.valuePtr();
  const double* x = fw.solution.data();
  std::array<double, kSumChunks> part_inflow{};
  int iterations = 0;

#pragma omp parallel num_threads(n_threads)
  {
    // Matrix values (the pattern never changes) and right-hand side, row by row. A face's h T is
    // computed alike in both its cells' rows and kept per value for the flows.
#pragma omp for schedule(static)
    for (int c = 0; c < n; ++c) {
      double diag = fs.pore_volume[c] / fm.bulk_modulus;
      double rhs = fs.water_volume[c] - fs.pore_volume[c];
      const unsigned on = fw.on_region_face[c] & open;
      for (int f = 0; f < 6; ++f) {
        if (!((on >> f) & 1u)) continue;
        const double t = h * boundaryConductance(fm, fw, c, f);
        diag += t;
        rhs += t * u_face[f];
      }
      for (int j = outer[c]; j < outer[c + 1]; ++j) {
        if (j == fw.diagonal_at[c]) continue;
        double v = 0.0;
        for (int s = 0; s < 2; ++s) {
          const std::int32_t f = fw.value_faces[j][s];
          if (f < 0) continue;
          const double t = h * faceConductance(fm, fw, f);
          fw.value_steps[j][s] = t;
          v -= t;
        }
        val[j] = v;
        diag -= v;
      }
      val[fw.diagonal_at[c]] = diag;
      fw.inv_diagonal[c] = 1.0 / diag;
      fw.mismatch_scale[c] = fm.bulk_modulus / fs.pore_volume[c];
      fw.rhs[c] = rhs;
      fw.solution[c] = fs.pressure[c];
    }
#pragma omp single
    {
      for (const WaterSource& s : fm.sources) fw.rhs[g.index(s.cell)] += sourceVolume(s, t0, t1);
      iterations = solvePressure(fm, fw);
    }

    // The flows from the solution and the new pressures, cell by cell: each face's volume is
    // computed alike in both its cells' rows, taken from one and given to the other (water is
    // conserved exactly).
#pragma omp for schedule(static)
    for (int k = 0; k < kSumChunks; ++k) {
      double in_k = 0.0;
      for (int c = rowChunkBegin(n, k); c < rowChunkBegin(n, k + 1); ++c) {
        double w = fs.water_volume[c];
        std::array<double, 3> up{}, low{};  // through the + and - faces, m^3
        for (int j = outer[c]; j < outer[c + 1]; ++j) {
          for (int s = 0; s < 2; ++s) {
            const std::int32_t f = fw.value_faces[j][s];
            if (f < 0) continue;
            const CellFace& cf = fw.faces[f];
            const double v = fw.value_steps[j][s] * (x[cf.c] - x[cf.d]);  // from cf.c to cf.d
            if (cf.c == c) {
              w -= v;
              up[cf.axis] += v;
            } else {
              w += v;
            }
          }
        }
        const unsigned on = fw.on_region_face[c] & open;
        for (int f = 0; f < 6; ++f) {
          if (!((on >> f) & 1u)) continue;
          const double v = h * boundaryConductance(fm, fw, c, f) * (u_face[f] - x[c]);  // into c
          w += v;
          in_k += v;
          if (f & 1) {
            up[f / 2] -= v;
          } else {
            low[f / 2] += v;
          }
        }
        fs.water_volume[c] = w;
        fs.pressure[c] = derivedPressure(fm.bulk_modulus, w, fs.pore_volume[c]);
        for (int a = 0; a < 3; ++a) {
          fs.face_flow[a][c] = up[a] / h;
          fs.low_face_flow[a][c] = low[a] / h;
        }
      }
      part_inflow[k] = in_k;
    }
#pragma omp single
    {
      *inflow += chunkSum(part_inflow);
      addSources(fm, fs, t0, t1);
      for (const WaterSource& s : fm.sources) {
        const int c = g.index(s.cell);
        fs.pressure[c] = derivedPressure(fm.bulk_modulus, fs.water_volume[c], fs.pore_volume[c]);
      }
    }
  }
  fw.last_iterations = iterations;
  fw.total_iterations += iterations;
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
    addSources(fm, fs, ta, tb);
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

void prepareFluidWorkspace(const Model& model, const State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  const CellGrid& g = fm.grid;
  FluidWorkspace& fw = ws.fluid;
  if (fw.built && fw.grid_n == g.n && fw.grid_origin == g.origin && fw.grid_width == g.width &&
      fw.centre_rule == fm.centre_rule && fw.pieces.size() == state.size()) {
    return;
  }
  fw = FluidWorkspace{};
  fw.grid_n = g.n;
  fw.grid_origin = g.origin;
  fw.grid_width = g.width;
  fw.centre_rule = fm.centre_rule;
  const int n = g.count();
  fw.pieces.assign(state.size(), SpherePieces{});
  fw.split_plane.assign(state.size(), Vec3::Zero());
  fw.split_mask.assign(state.size(), -1);
  fw.split_order.assign(state.size(), 0);
  fw.passing_on.assign(state.size(), 0);
  fw.chunk_solid.assign(static_cast<std::size_t>(kSumChunks) * n, 0.0);
  fw.chunk_cut_force.assign(static_cast<std::size_t>(kSumChunks) * n, Vec3::Zero());
  fw.cell_permeability_factor.assign(n, 1.0);
  fw.force_factor.assign(n, Vec3::Zero());
  fw.gradient.assign(n, Vec3::Zero());

  // Internal faces: each cell to its + neighbour (wrapping on periodic axes of two or more cells).
  std::vector<Eigen::Triplet<double>> pattern;
  for (int c = 0; c < n; ++c) {
    pattern.emplace_back(c, c, 1.0);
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
      fw.faces.push_back(cf);
      fw.face_conductance.push_back(g.faceArea(a) / g.width[a]);
      pattern.emplace_back(cf.c, cf.d, 1.0);
      pattern.emplace_back(cf.d, cf.c, 1.0);
    }
  }
  fw.matrix.resize(n, n);
  fw.matrix.setFromTriplets(pattern.begin(), pattern.end());
  fw.matrix.makeCompressed();
  auto position = [&](int row, int col) {
    const int* inner = fw.matrix.innerIndexPtr();
    const int* begin = inner + fw.matrix.outerIndexPtr()[row];
    const int* end = inner + fw.matrix.outerIndexPtr()[row + 1];
    return static_cast<std::int32_t>(std::lower_bound(begin, end, col) - inner);
  };
  fw.diagonal_at.resize(n);
  for (int c = 0; c < n; ++c) fw.diagonal_at[c] = position(c, c);
  fw.value_faces.assign(fw.matrix.nonZeros(), {-1, -1});
  for (std::size_t f = 0; f < fw.faces.size(); ++f) {
    CellFace& cf = fw.faces[f];
    cf.at_cd = position(cf.c, cf.d);
    cf.at_dc = position(cf.d, cf.c);
    // Two faces share a value only across a periodic axis of two cells.
    for (std::int32_t at : {cf.at_cd, cf.at_dc}) {
      auto& slot = fw.value_faces[at];
      slot[slot[0] < 0 ? 0 : 1] = static_cast<std::int32_t>(f);
    }
  }
  fw.value_steps.assign(fw.matrix.nonZeros(), {0.0, 0.0});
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
  for (Eigen::VectorXd* v : {&fw.rhs, &fw.solution, &fw.residual, &fw.direction, &fw.product,
                             &fw.preconditioned, &fw.inv_diagonal, &fw.mismatch_scale}) {
    v->setZero(n);
  }
  fw.built = true;
}

void updatePorePressure(const Model& model, State& state, Workspace& ws) {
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
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
      for (int c = 0; c < n; ++c) {
        fw.cell_permeability_factor[c] = permeabilityFactor(fm, cellPorosity(fm, fs, c));
      }
    }
    fs.time = t1;
    if (fm.scheme == FluidModel::Scheme::kImplicit) {
      // Writes every face flow, and derives the pressures itself.
      implicitStep(fm, threadCount(model), fw, fs, t0, t1, &fs.boundary_inflow);
      return;
    }
    for (int a = 0; a < 3; ++a) {
      std::fill(fs.face_flow[a].begin(), fs.face_flow[a].end(), 0.0);
      std::fill(fs.low_face_flow[a].begin(), fs.low_face_flow[a].end(), 0.0);
    }
    explicitStep(fm, fw, fs, t0, t1, &fs.boundary_inflow);
  }
  for (int c = 0; c < n; ++c) {
    fs.pressure[c] = derivedPressure(fm.bulk_modulus, fs.water_volume[c], fs.pore_volume[c]);
  }
}

}  // namespace qs::core
