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
// solved by Jacobi-preconditioned conjugate gradients from the last pressure. The flows are then
// taken from the solution and applied to W face by face (each face adds to one cell what it takes
// from the other), and u is derived from W again: the solver's tolerance only decides how close
// that u is to the solver's (to max |residual_c| E_w/PV_c), never whether water is conserved.
//
// The seed's explicit update is the same with u taken at the start of each sub-step; it is stable
// while h_sub * max_c (2 sum_d T + sum_b 2T)/(PV_c/E_w) <= 2 (Gershgorin), so the step is split
// into that many sub-steps automatically.
#include <algorithm>
#include <cmath>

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

// Max over cells of |r_c| E_w / PV_c: how far the pressure derived from the flows of this
// iterate would be from the iterate itself, Pa.
double pressureMismatch(const FluidModel& fm, const FluidState& fs, const Eigen::VectorXd& r) {
  double m = 0.0;
  for (Eigen::Index c = 0; c < r.size(); ++c) {
    m = std::max(m, std::fabs(r[c]) * fm.bulk_modulus / fs.pore_volume[c]);
  }
  return m;
}

void implicitStep(const FluidModel& fm, FluidWorkspace& fw, FluidState& fs, double t0, double t1,
                  double* inflow) {
  const double h = t1 - t0;
  const CellGrid& g = fm.grid;
  const int n = g.count();
  std::array<double, 6> u_face{};
  for (int f = 0; f < 6; ++f) u_face[f] = facePressure(fm.faces[f], t1);

  // Matrix values and right-hand side, in place (the pattern never changes).
  double* val = fw.matrix.valuePtr();
  std::fill(val, val + fw.matrix.nonZeros(), 0.0);
  for (int c = 0; c < n; ++c) {
    val[fw.diagonal_at[c]] = fs.pore_volume[c] / fm.bulk_modulus;
    fw.rhs[c] = fs.water_volume[c] - fs.pore_volume[c];
  }
  for (const WaterSource& s : fm.sources) fw.rhs[g.index(s.cell)] += sourceVolume(s, t0, t1);
  for (int f = 0; f < 6; ++f) {
    if (!boundedFaceOpen(fm, f)) continue;
    for (int c = 0; c < n; ++c) {
      if (!onFace(g, g.cell(c), f)) continue;
      const double t = h * boundaryConductance(fm, fw, c, f);
      val[fw.diagonal_at[c]] += t;
      fw.rhs[c] += t * u_face[f];
    }
  }
  for (std::size_t f = 0; f < fw.faces.size(); ++f) {
    const CellFace& cf = fw.faces[f];
    const double t = h * faceConductance(fm, fw, f);
    val[fw.diagonal_at[cf.c]] += t;
    val[fw.diagonal_at[cf.d]] += t;
    val[cf.at_cd] -= t;
    val[cf.at_dc] -= t;
  }

  // Jacobi-preconditioned conjugate gradients, warm-started from the last pressure.
  for (int c = 0; c < n; ++c) fw.inv_diagonal[c] = 1.0 / val[fw.diagonal_at[c]];
  Eigen::VectorXd& x = fw.solution;
  for (int c = 0; c < n; ++c) x[c] = fs.pressure[c];
  fw.product.noalias() = fw.matrix * x;
  fw.residual = fw.rhs - fw.product;
  int it = 0;
  if (pressureMismatch(fm, fs, fw.residual) > fm.solver_tolerance) {
    fw.preconditioned = fw.inv_diagonal.cwiseProduct(fw.residual);
    fw.direction = fw.preconditioned;
    double rz = fw.residual.dot(fw.preconditioned);
    while (it < fm.solver_max_iterations) {
      fw.product.noalias() = fw.matrix * fw.direction;
      const double pq = fw.direction.dot(fw.product);
      if (!(pq > 0.0)) break;
      const double alpha = rz / pq;
      x += alpha * fw.direction;
      fw.residual -= alpha * fw.product;
      ++it;
      if (pressureMismatch(fm, fs, fw.residual) <= fm.solver_tolerance) break;
      fw.preconditioned = fw.inv_diagonal.cwiseProduct(fw.residual);
      const double rz_new = fw.residual.dot(fw.preconditioned);
      fw.direction = fw.preconditioned + (rz_new / rz) * fw.direction;
      rz = rz_new;
    }
  }
  fw.last_iterations = it;
  fw.total_iterations += it;

  applyFlows(fm, fw, fs, x, u_face, h, inflow);
  addSources(fm, fs, t0, t1);
  for (int a = 0; a < 3; ++a) {
    for (int c = 0; c < n; ++c) {
      fs.face_flow[a][c] /= h;
      fs.low_face_flow[a][c] /= h;
    }
  }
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
  fw.solid.assign(n, 0.0);
  fw.cell_permeability_factor.assign(n, 1.0);
  fw.force_factor.assign(n, Vec3::Zero());
  fw.gradient.assign(n, Vec3::Zero());
  fw.cell_cut_force.assign(n, Vec3::Zero());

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
  for (CellFace& cf : fw.faces) {
    cf.at_cd = position(cf.c, cf.d);
    cf.at_dc = position(cf.d, cf.c);
  }
  // Drained faces: the face pressure acts half a cell from the centre.
  fw.boundary_conductance.assign(6 * static_cast<std::size_t>(n), 0.0);
  for (int c = 0; c < n; ++c) {
    const Vec3i p = g.cell(c);
    for (int f = 0; f < 6; ++f) {
      const int a = f / 2;
      if (g.periodic[a] || !onFace(g, p, f)) continue;
      fw.boundary_conductance[6 * c + f] = g.faceArea(a) / (0.5 * g.width[a]);
    }
  }
  for (Eigen::VectorXd* v : {&fw.rhs, &fw.solution, &fw.residual, &fw.direction, &fw.product,
                             &fw.preconditioned, &fw.inv_diagonal}) {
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
      for (int c = 0; c < n; ++c) {
        fw.cell_permeability_factor[c] = permeabilityFactor(fm, cellPorosity(fm, fs, c));
      }
    }
    for (int a = 0; a < 3; ++a) {
      std::fill(fs.face_flow[a].begin(), fs.face_flow[a].end(), 0.0);
      std::fill(fs.low_face_flow[a].begin(), fs.low_face_flow[a].end(), 0.0);
    }
    if (fm.scheme == FluidModel::Scheme::kImplicit) {
      implicitStep(fm, fw, fs, t0, t1, &fs.boundary_inflow);
    } else {
      explicitStep(fm, fw, fs, t0, t1, &fs.boundary_inflow);
    }
    fs.time = t1;
  }
  for (int c = 0; c < n; ++c) {
    fs.pressure[c] = derivedPressure(fm.bulk_modulus, fs.water_volume[c], fs.pore_volume[c]);
  }
}

}  // namespace qs::core
