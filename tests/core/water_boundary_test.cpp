// The closed faces of the test against theory: the water's boundary moving with the side and
// plate elements (BoundaryModel::moving_water_boundary, pore_volume.cpp), the u an element feels
// (elementPorePressure, boundary.cpp) and the rigid loading plate (integrate.cpp).
//
// Moving boundary. An element of pass-on area A, outward along axis a with sign s, adds
//     dPV = A s (travel_a - reference)
// to its cells, shared by its volume pieces V_c / V. With no flow, u = E_w (W - PV)/PV, so an
// element pushed out by d lowers u by E_w A d / PV and is pushed back with the extra force
// E_w A^2 d / PV (a spring of stiffness k = E_w A^2 / PV). The water's stored energy
//     E = E_w (PV - W - W ln(PV / W))   (dE/dPV = -u, E ~ E_w W eps^2 / 2 at PV = W (1 + eps))
// then gives the pass-on force as -dE/dx: u A = sum_c u_c dPV_c/dx_out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "core/boundary.h"
#include "core/integrate.h"
#include "core/model.h"
#include "core/particles.h"
#include "core/pore_water.h"
#include "core/sphere_box.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kQuartz = 2650.0;  // grain density, kg/m^3

double sphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// A bounded, closed region of nx x ny x nz cells of width w from the origin, real water that does
// not flow (K = 0: undrained), gravity down (Darcy's gamma_w needs it), one thread.
Model closedBox(int nx, int ny, int nz, double w) {
  Model m;
  m.domain.lo = Vec3::Zero();
  m.domain.hi = Vec3(nx * w, ny * w, nz * w);
  m.fluid.enabled = true;
  m.fluid.grid.origin = Vec3::Zero();
  m.fluid.grid.width = Vec3::Constant(w);
  m.fluid.grid.n = Vec3i(nx, ny, nz);
  m.fluid.bulk_modulus = 2.2e9;
  m.fluid.permeability = Vec3::Zero();
  m.n_threads = 1;
  // Every face closed: the sides and the plate pass their cells' u on and move the water's
  // boundary (used where side_pressure, plate_projected_area or moving_water_boundary are set).
  for (ElementType t : {ElementType::kLoadingPlate, ElementType::kSideLow, ElementType::kSideHigh}) {
    m.boundary.water_load[static_cast<int>(t)] = BoundaryModel::WaterLoad::kCellPressure;
  }
  return m;
}

// Volume of sphere (x, r) in cell c of the grid, by the box formula (independent of the pieces).
double cellShare(const CellGrid& g, const Vec3& x, double r, int c) {
  const Vec3 lo = g.origin + g.cell(c).cast<double>().cwiseProduct(g.width);
  return sphereBoxVolume(x, r, lo, lo + g.width);
}

// Moves element i by dx, as the integrator does: position and travel together.
void move(State& s, std::size_t i, const Vec3& dx) {
  s.x[i] += dx;
  s.travel[i] += dx;
}

// Per cell, the pore volume with the moving water boundary minus that without, at the same
// positions (fresh states and workspaces: nothing cached is shared).
std::vector<double> boundaryVolume(const Model& model, const State& state) {
  Model off = model, on = model;
  off.boundary.moving_water_boundary = false;
  on.boundary.moving_water_boundary = true;
  State s_off = state, s_on = state;
  Workspace ws_off, ws_on;
  initFluid(off, s_off, ws_off);
  initFluid(on, s_on, ws_on);
  std::vector<double> d(s_on.fluid.pore_volume.size());
  for (std::size_t c = 0; c < d.size(); ++c) {
    d[c] = s_on.fluid.pore_volume[c] - s_off.fluid.pore_volume[c];
  }
  return d;
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }

// ---------------------------------------------------------------------------------------------
// 1a. Pore-volume bookkeeping.

// Side elements moved out by d make room for pi r^2 d of water, shared by their volume pieces;
// motion along the face, and every non-boundary element's motion, makes none.
TEST(WaterBoundary, SideElementMovedOutAddsPiR2DSharedByItsPieces) {
  const double w = 4e-3, d = 1e-4;
  Model m = closedBox(2, 2, 2, w);
  m.boundary.side_pressure = true;
  const CellGrid& g = m.fluid.grid;
  State s;
  // kSideLow cut by the x = 4 mm and z = 4 mm planes; kSideHigh by x = 4 mm only.
  const double r_lo = 1.0e-3, r_hi = 1.2e-3;
  addParticle(s, Vec3(3.6e-3, 1.6e-3, 4.3e-3), r_lo, kQuartz, ElementType::kSideLow);
  addParticle(s, Vec3(4.5e-3, 6.4e-3, 2.0e-3), r_hi, kQuartz, ElementType::kSideHigh);
  addParticle(s, Vec3(2.0e-3, 6.0e-3, 6.0e-3), 1.0e-3, kQuartz, ElementType::kInterior);
  addParticle(s, Vec3(6.0e-3, 2.0e-3, 1.5e-3), 1.0e-3, kQuartz, ElementType::kBasePlate);
  prepareState(s, 0);
  move(s, 0, Vec3(0.05e-3, -d, 0.0));  // out through -y by d, and along the face
  move(s, 1, Vec3(0.0, d, -0.02e-3));  // out through +y by d
  move(s, 2, Vec3(0.0, -d, d));        // interior and base plate: no boundary of the water
  move(s, 3, Vec3(0.0, -d, -d));

  const std::vector<double> dpv = boundaryVolume(m, s);
  const double a_lo = kPi * r_lo * r_lo, a_hi = kPi * r_hi * r_hi;
  const double total = (a_lo + a_hi) * d;
  EXPECT_NEAR(sum(dpv), total, 1e-12 * total);
  // Cell by cell: each element's pi r^2 d times its fraction V_c / V in the cell.
  int shared_cells = 0;
  for (int c = 0; c < g.count(); ++c) {
    const double f_lo = cellShare(g, s.x[0], r_lo, c) / sphereVolume(r_lo);
    const double f_hi = cellShare(g, s.x[1], r_hi, c) / sphereVolume(r_hi);
    if (f_lo > 0.0 && f_lo < 1.0) ++shared_cells;
    EXPECT_NEAR(dpv[c], a_lo * d * f_lo + a_hi * d * f_hi, 1e-12 * total) << "cell " << c;
  }
  EXPECT_EQ(shared_cells, 4);  // the kSideLow element really is split four ways

  // Where the water passes through the sides (drained), they are no water boundary.
  m.boundary.water_load[static_cast<int>(ElementType::kSideLow)] = BoundaryModel::WaterLoad::kFacePressure;
  m.boundary.water_load[static_cast<int>(ElementType::kSideHigh)] = BoundaryModel::WaterLoad::kFacePressure;
  for (double v : boundaryVolume(m, s)) EXPECT_EQ(v, 0.0);
}

// The plate's element adds its share of the plate area, pi r^2 A_plate / sum(pi r^2), times its
// vertical travel beyond the reference: pressed down below it, it takes water room away.
TEST(WaterBoundary, PlateElementAddsItsShareOfThePlateAreaTimesTravelFromReference) {
  const double w = 4e-3, d = 1e-4, r = 0.9e-3;
  Model m = closedBox(2, 2, 2, w);
  BoundaryModel& b = m.boundary;
  b.plate_area = 4.0 * w * w;
  b.plate_projected_area = 5.0 * kPi * r * r;  // as if the plate had five such elements
  b.water_boundary_reference = {-0.3e-3};       // where the top closed, m
  const double reference = b.water_boundary_reference[0];
  const CellGrid& g = m.fluid.grid;
  State s;
  addParticle(s, Vec3(4.2e-3, 3.5e-3, 7.0e-3), r, kQuartz, ElementType::kLoadingPlate);
  prepareState(s, 0);
  move(s, 0, Vec3(0.1e-3, 0.0, reference - d));  // d below the reference
  const double area = kPi * r * r * b.plate_area / b.plate_projected_area;

  std::vector<double> dpv = boundaryVolume(m, s);
  EXPECT_NEAR(sum(dpv), -area * d, 1e-12 * area * d);
  int shared_cells = 0;
  for (int c = 0; c < g.count(); ++c) {
    const double f = cellShare(g, s.x[0], r, c) / sphereVolume(r);
    if (f > 0.0 && f < 1.0) ++shared_cells;
    EXPECT_NEAR(dpv[c], -area * d * f, 1e-12 * area * d) << "cell " << c;
  }
  EXPECT_EQ(shared_cells, 4);  // split by the x and y planes
  // At the reference it displaces nothing; 2d above it, it makes room for 2 A d.
  move(s, 0, Vec3(0.0, 0.0, d));
  for (double v : boundaryVolume(m, s)) EXPECT_NEAR(v, 0.0, 1e-12 * area * d);
  move(s, 0, Vec3(0.0, 0.0, 2.0 * d));
  dpv = boundaryVolume(m, s);
  EXPECT_NEAR(sum(dpv), 2.0 * area * d, 1e-12 * area * d);
  // With the top drained the platen is no water boundary.
  b.water_load[static_cast<int>(ElementType::kLoadingPlate)] = BoundaryModel::WaterLoad::kFacePressure;
  for (double v : boundaryVolume(m, s)) EXPECT_EQ(v, 0.0);
}

// ---------------------------------------------------------------------------------------------
// 1b. Undrained restoring response.

// A side element wholly inside its cell, moved out (in) by d in a closed saturated grid: its
// cell's u falls (rises) by E_w pi r^2 d / PV, the other cell's stays 0, and the side force
// (P_c - u) pi r^2 grows (shrinks) by E_w (pi r^2)^2 d / PV: the water pushes it back.
TEST(WaterBoundary, UndrainedSideElementMovedOutLowersPressureAndIsPushedBack) {
  const double w = 4e-3, r = 1e-3, p_c = 1e5;
  const double area = kPi * r * r;
  for (double d : {1e-6, -1e-6}) {
    for (bool moving : {true, false}) {
      Model m = closedBox(2, 1, 1, w);
      m.boundary.side_pressure = true;
      m.boundary.moving_water_boundary = moving;
      Inputs in;
      in.confining_pressure = p_c;
      State s;
      addParticle(s, Vec3(2e-3, 2e-3, 2e-3), r, kQuartz, ElementType::kSideLow);
      prepareState(s, 0);
      Workspace ws;
      initFluid(m, s, ws);  // saturated at u = 0
      const double w0 = totalWaterVolume(s.fluid);
      move(s, 0, Vec3(0.0, -d, 0.0));
      s.time += 1e-6;
      computePoreVolumes(m, s, ws);
      updatePorePressure(m, s, ws);
      EXPECT_EQ(totalWaterVolume(s.fluid), w0);  // undrained
      EXPECT_EQ(s.fluid.pressure[1], 0.0);
      const double u = s.fluid.pressure[0];
      EXPECT_EQ(elementPorePressure(m, s, ws, 0), u);
      for (Vec3& f : s.force) f.setZero();
      addBoundaryLoads(m, s, ws, in);
      const double extra = s.force[0].y() - p_c * area;  // beyond the confining force, N
      if (!moving) {
        // Without the moving boundary the element's motion changes no water, nothing holds it.
        EXPECT_EQ(u, 0.0);
        EXPECT_NEAR(extra, 0.0, 1e-12 * p_c * area);  // rounding of the two products only
        continue;
      }
      const double pv = s.fluid.pore_volume[0];
      const double du = m.fluid.bulk_modulus * area * d / pv;
      // u = E_w (W - PV)/PV with W - PV = -pi r^2 d exactly: the 1 % of the brief is met by
      // far; 1e-9 leaves room for the rounding of W - PV only.
      EXPECT_NEAR(u, -du, 1e-9 * std::fabs(du));
      EXPECT_NEAR(extra, du * area, 1e-9 * std::fabs(du) * area);
      EXPECT_GT(extra * d, 0.0);  // restoring: inward (+y) when moved out, outward when in
    }
  }
}

// Released with u = 0 under the confining force, the side element of an undrained cell swings
// about the d at which u = P_c, d_eq = P_c PV / (E_w A), as a mass on the spring k = E_w A^2/PV:
// x(t) = d_eq (1 - cos(omega t)) inward, omega = sqrt(k/m). Velocity Verlet with the water in the
// loop keeps kinetic + water + confining energy to O((omega dt)^2): the coupling pumps nothing.
TEST(WaterBoundary, UndrainedSideElementSwingsOnTheWaterSpringWithoutGainingEnergy) {
  const double w = 4e-3, r = 1e-3, p_c = 1e5;
  const double area = kPi * r * r;
  Model m = closedBox(2, 1, 1, w);
  m.boundary.side_pressure = true;
  m.boundary.moving_water_boundary = true;
  Inputs in;
  in.confining_pressure = p_c;
  State s;
  addParticle(s, Vec3(2e-3, 2e-3, 2e-3), r, kQuartz, ElementType::kSideLow);
  prepareState(s, 0);
  Workspace ws;
  initFluid(m, s, ws);
  const double pv0 = s.fluid.pore_volume[0], w_c = s.fluid.water_volume[0];
  const double e_w = m.fluid.bulk_modulus, mass = s.mass[0];
  const double k = e_w * area * area / pv0, omega = std::sqrt(k / mass);
  const double d_eq = p_c * pv0 / (e_w * area);
  const double period = 2.0 * kPi / omega;  // ~35 us
  m.dt = period / 400.0;
  const double y0 = s.x[0].y();
  auto energy = [&] {
    const double pv = s.fluid.pore_volume[0];
    const double water = e_w * (pv - w_c - w_c * std::log1p((pv - w_c) / w_c));
    return 0.5 * mass * s.v[0].squaredNorm() + water - p_c * area * (s.x[0].y() - y0);
  };
  auto forces = [&] {
    for (Vec3& f : s.force) f.setZero();
    computePoreVolumes(m, s, ws);
    updatePorePressure(m, s, ws);
    addBoundaryLoads(m, s, ws, in);
  };
  forces();
  const double e0 = energy();
  const double scale = p_c * area * d_eq;  // the swing's energy, J
  double max_drift = 0.0, max_in = 0.0, t_max_in = 0.0, max_dev = 0.0;
  const int n_steps = 3 * 400;  // three periods
  for (int n = 1; n <= n_steps; ++n) {
    kickDrift(m, s, in);
    forces();
    kick(m, s, in);
    const double t = n * m.dt, y = s.x[0].y() - y0;
    max_drift = std::max(max_drift, std::fabs(energy() - e0));
    max_dev = std::max(max_dev, std::fabs(y - d_eq * (1.0 - std::cos(omega * t))));
    if (n <= 400 && y > max_in) {
      max_in = y;
      t_max_in = t;
    }
  }
  EXPECT_NEAR(max_in, 2.0 * d_eq, 0.01 * d_eq);
  EXPECT_NEAR(t_max_in, 0.5 * period, 0.01 * period);
  EXPECT_LT(max_dev, 0.01 * d_eq);
  EXPECT_LT(max_drift, 1e-3 * scale);
}

// ---------------------------------------------------------------------------------------------
// 1c. Energy consistency.

// The pass-on force is -dE/dx of the water's energy: with cell pressures u_c held, the water's
// push on an element along its outward normal, u A, equals sum_c u_c dPV_c/dx_out, where the
// boundary's part of dPV_c/dx_out (central difference about the reference) is A V_c / V.
// Checked for a side element and a plate element, each split among four cells.
TEST(WaterBoundary, PassOnForceIsMinusTheWaterEnergyGradient) {
  const double w = 4e-3, h = 1e-7;
  struct Case {
    ElementType type;
    Vec3 x;
    double r;
    int axis;
    double sign;  // outward
  };
  const Case cases[] = {
      {ElementType::kSideLow, Vec3(3.6e-3, 3.7e-3, 2.0e-3), 1.0e-3, 1, -1.0},  // cut by x and y
      {ElementType::kLoadingPlate, Vec3(4.3e-3, 6.0e-3, 3.5e-3), 0.9e-3, 2, 1.0},  // x and z
  };
  for (const Case& k : cases) {
    Model m = closedBox(2, 2, 2, w);
    BoundaryModel& b = m.boundary;
    b.side_pressure = true;  // with no confining pressure: the water's force only
    b.plate_area = 4.0 * w * w;
    b.plate_projected_area = 3.0 * kPi * k.r * k.r;
    b.water_boundary_reference = {0.2e-3};
    const CellGrid& g = m.fluid.grid;
    State s;
    addParticle(s, k.x, k.r, kQuartz, k.type);
    prepareState(s, 0);
    const PassOn p = pressurePassOn(b, k.type, k.r, 0);
    ASSERT_EQ(p.axis, k.axis);
    ASSERT_EQ(p.sign, k.sign);
    // At the reference: the water pushes out with u A.
    Vec3 ref = Vec3::Zero();
    ref[k.axis] = p.reference;
    move(s, 0, ref);
    std::vector<double> u(g.count());
    for (int c = 0; c < g.count(); ++c) u[c] = 1000.0 * (1 + 3 * c) + 250.0 * c * c;  // Pa
    Workspace ws;
    initFluid(m, s, ws);
    s.fluid.pressure = u;
    for (Vec3& f : s.force) f.setZero();
    addBoundaryLoads(m, s, ws);
    const double push = k.sign * s.force[0][k.axis];  // outward, N
    // Central difference of the boundary's volume about the reference.
    Vec3 dx = Vec3::Zero();
    dx[k.axis] = k.sign * h;
    State out = s, in = s;
    move(out, 0, dx);
    move(in, 0, -dx);
    const std::vector<double> v_out = boundaryVolume(m, out), v_in = boundaryVolume(m, in);
    double work_rate = 0.0;  // sum_c u_c dPV_c/dx_out, N
    int shared_cells = 0;
    for (int c = 0; c < g.count(); ++c) {
      const double dpv = (v_out[c] - v_in[c]) / (2.0 * h);
      const double expected = p.area * cellShare(g, s.x[0], k.r, c) / sphereVolume(k.r);
      if (expected > 0.0 && expected < p.area) ++shared_cells;
      EXPECT_NEAR(dpv, expected, 1e-6 * p.area) << "cell " << c;
      work_rate += u[c] * dpv;
    }
    EXPECT_EQ(shared_cells, 4);
    EXPECT_GT(push, 0.0);
    EXPECT_NEAR(push, work_rate, 1e-6 * push);
    // The element's u is the piece-weighted one, not its centre cell's (else this test is weak).
    const double u_centre = u[g.index(g.cellOf(s.x[0]))];
    EXPECT_GT(std::fabs(push - u_centre * p.area), 0.05 * push);
  }
}

// The water's pressure force on a boundary element that carries water room with it is -dE/dx
// along every axis, not only the outward one. A side element moved out by 3 mm (beyond the 4r/3
// at which its room pi r^2 d exceeds its volume) and cut by the x and z planes: the fluid
// stage's force on it, less buoyancy and its drag share, plus the boundary's pass-on force equal
// sum_c u_c dPV_c/dx_a, PV_c the whole pore volume (solid pieces and moved room), by central
// differences with u held. The drag share is that of a body of net volume V - dv, as the cells'
// solid volumes count it (the per-cell factor of pore_force.cpp times (1 - dv/V) V_c).
TEST(WaterBoundary, BoundaryElementWaterForceIsMinusTheEnergyGradientAlongEveryAxis) {
  const double w = 4e-3, h = 1e-7, r = 1.0e-3, out = 3e-3;
  Model m = closedBox(2, 2, 2, w);
  m.boundary.side_pressure = true;  // with no confining pressure: the water's force only
  m.boundary.moving_water_boundary = true;
  const CellGrid& g = m.fluid.grid;
  State s;
  addParticle(s, Vec3(3.6e-3, 2.5e-3, 4.3e-3), r, kQuartz, ElementType::kSideLow);
  prepareState(s, 0);
  s.travel[0].y() = -out;  // moved out through -y (the position is where it is now)
  const double dv = kPi * r * r * out, f = dv / sphereVolume(r);
  ASSERT_GT(f, 2.0);
  std::vector<double> u(g.count());
  for (int c = 0; c < g.count(); ++c) u[c] = 1000.0 * (1 + 3 * c) + 250.0 * c * c;  // Pa
  // The whole pore volume per cell with the element at x.
  const auto pore = [&](const Vec3& x) {
    State t = s;
    t.travel[0] += x - t.x[0];
    t.x[0] = x;
    Workspace ws;
    initFluid(m, t, ws);
    return t.fluid.pore_volume;
  };
  Workspace ws;
  initFluid(m, s, ws);
  s.fluid.pressure = u;
  s.fluid.time = s.time;  // the water is not advanced: u is held
  for (Vec3& x : s.force) x.setZero();
  addFluidForces(m, s, ws);
  const SpherePieces& sp = ws.fluid.pieces[0];
  ASSERT_EQ(sp.mask, 5);  // cut by an x plane and a z plane
  Vec3 drag = Vec3::Zero();
  forEachPiece(sp, [&](int k, double vol) { drag += vol * ws.fluid.force_factor[sp.cell[k]]; });
  Vec3 force = s.force[0] + m.fluid.density * sphereVolume(r) * m.gravity - (1.0 - f) * drag;
  for (Vec3& x : s.force) x.setZero();
  addBoundaryLoads(m, s, ws);
  force += s.force[0];
  for (int a = 0; a < 3; ++a) {
    Vec3 dx = Vec3::Zero();
    dx[a] = h;
    const std::vector<double> plus = pore(s.x[0] + dx), minus = pore(s.x[0] - dx);
    double expected = 0.0;  // sum_c u_c dPV_c/dx_a, N
    for (int c = 0; c < g.count(); ++c) expected += u[c] * (plus[c] - minus[c]) / (2.0 * h);
    SCOPED_TRACE(a);
    // Central differences of the closed-form volumes: exact for the moved room's linear part,
    // O(h^2 / r^2) ~ 1e-8 for the pieces' curvature.
    EXPECT_NEAR(force[a], expected, 1e-6 * std::fabs(expected) + 1e-9);
    if (a != 1) {
      EXPECT_GT(std::fabs(expected), 1e-3);  // the axes along the face matter
    }
  }
}

// The runaway that blew the liquefied specimen up, in one element: a side element that has
// bulged out by 3 mm (its water room 2.25 times its volume) sliding along the face of a closed,
// x-periodic row of cells of real water and sand permeability (K = 1e-4 m/s). Moving, it carries
// its net room (dv - V) into the cell ahead faster than Darcy flow can even it out, so the
// pressure falls ahead of it and rises behind. As a body of net volume V - dv it is pushed back
// (towards the higher pressure), and the flow dissipates its energy: it comes to rest within
// its cell, and its kinetic energy in x and y plus the water's stored energy never grow. Pushed
// as a grain of volume V (the cut-face force on its solid alone), it was driven on into the low
// pressure it made ahead of it: from 0.02 m/s to over 100 m/s within 0.4 ms.
TEST(WaterBoundary, ElementCarryingMoreWaterRoomThanSolidDoesNotRunAwayAlongTheFace) {
  const double w = 4e-3, r = 1e-3, v0 = 0.02, x0 = 7.5e-3;  // cut by the face x = 8 mm
  Model m = closedBox(3, 1, 1, w);
  m.domain.periodic = {true, false, false};
  m.fluid.grid.periodic = {true, false, false};
  m.fluid.permeability = Vec3::Constant(1e-4);
  m.boundary.side_pressure = true;
  m.boundary.moving_water_boundary = true;
  m.dt = 2e-7;
  State s;
  addParticle(s, Vec3(x0, 2.0e-3, 2.0e-3), r, kQuartz, ElementType::kSideLow);
  prepareState(s, 0);
  s.travel[0].y() = -3e-3;
  s.v[0].x() = v0;
  Workspace ws;
  initFluid(m, s, ws);  // saturated at u = 0 with its room
  const double e_w = m.fluid.bulk_modulus, mass = s.mass[0];
  auto energy = [&] {
    double e = 0.5 * mass * (s.v[0].x() * s.v[0].x() + s.v[0].y() * s.v[0].y());
    for (std::size_t c = 0; c < s.fluid.water_volume.size(); ++c) {
      const double pv = s.fluid.pore_volume[c], wc = s.fluid.water_volume[c];
      e += e_w * (pv - wc - wc * std::log1p((pv - wc) / wc));
    }
    return e;
  };
  auto forces = [&] {
    for (Vec3& f : s.force) f.setZero();
    computePoreVolumes(m, s, ws);
    updatePorePressure(m, s, ws);
    addFluidForces(m, s, ws);
    addBoundaryLoads(m, s, ws);
    s.force[0].z() = 0.0;  // held in its layer: only the motion along the face is looked at
  };
  forces();
  const double e0 = energy();
  double v_max = 0.0, x_min = x0, x_max = x0, gain = 0.0;
  for (int n = 0; n < 10000; ++n) {  // 2 ms: at v0 it would cross a twentieth of its cell
    kickDrift(m, s);
    forces();
    kick(m, s);
    v_max = std::max(v_max, std::fabs(s.v[0].x()));
    x_min = std::min(x_min, s.travel[0].x() + x0);
    x_max = std::max(x_max, s.travel[0].x() + x0);
    gain = std::max(gain, energy() - e0);
  }
  EXPECT_LE(v_max, v0);
  EXPECT_LT(std::fabs(s.v[0].x()), 0.01 * v0);  // at rest
  EXPECT_GT(x_min, x0 - 0.1e-3);
  EXPECT_LT(x_max, x0 + 0.1e-3);
  EXPECT_LT(gain, 1e-6 * e0);  // round-off of the water's energy only
}

// ---------------------------------------------------------------------------------------------
// 2. Rigid loading plate.

struct PlateRig {
  Model model;
  Inputs inputs;
  State state;
};

// Three plate elements of different sizes, velocities and spins, and one interior grain.
PlateRig plateRig() {
  PlateRig p;
  p.model.domain.hi = Vec3::Constant(0.02);
  p.model.dt = 1e-5;
  p.model.n_threads = 1;
  p.model.boundary.plate_rigid = true;
  State& s = p.state;
  addParticle(s, Vec3(0.004, 0.01, 0.018), 1.0e-3, kQuartz, ElementType::kLoadingPlate);
  addParticle(s, Vec3(0.010, 0.01, 0.018), 1.5e-3, kQuartz, ElementType::kLoadingPlate);
  addParticle(s, Vec3(0.016, 0.01, 0.018), 0.7e-3, kQuartz, ElementType::kLoadingPlate);
  addParticle(s, Vec3(0.010, 0.01, 0.005), 1.2e-3, kQuartz, ElementType::kInterior);
  prepareState(s, 0);
  s.v = {Vec3(0.01, -0.02, 0.03), Vec3(-0.04, 0.0, 0.01), Vec3(0.02, 0.05, -0.06),
         Vec3(0.1, 0.2, -0.3)};
  s.w = {Vec3(1.0, 2.0, 3.0), Vec3(-4.0, 0.0, 1.0), Vec3(0.0, 0.0, 5.0), Vec3(1.0, -1.0, 2.0)};
  return p;
}

const std::vector<Vec3> kForces1 = {Vec3(0.1, -0.2, 0.3), Vec3(-0.05, 0.4, -0.9),
                                    Vec3(0.02, 0.0, 0.15), Vec3(0.3, 0.1, -0.2)};  // N
const std::vector<Vec3> kForces2 = {Vec3(-0.3, 0.1, 0.05), Vec3(0.2, -0.1, 0.6),
                                    Vec3(0.0, 0.25, -0.4), Vec3(-0.1, 0.2, 0.4)};  // N
const Vec3 kTorque(1e-6, -2e-6, 3e-6);                                             // N m

Vec3 plateMomentum(const State& s) {
  Vec3 p = Vec3::Zero();
  for (int i = 0; i < 3; ++i) p += s.mass[i] * s.v[i];
  return p;
}

// One velocity-Verlet step with forces f1 before the drift and f2 after it.
void plateStep(PlateRig& p) {
  State& s = p.state;
  s.force = kForces1;
  s.torque.assign(4, kTorque);
  kickDrift(p.model, s, p.inputs);
  s.force = kForces2;
  kick(p.model, s, p.inputs);
}

// The plate moves as one body: v = (sum m v + h sum F)/sum m after each half kick h, no spin, and
// its momentum changes by h (sum F1 + sum F2) (dt times the mean force). The grain is not tied.
TEST(RigidPlate, ElementsShareTheMomentumWeightedVelocityAndDoNotSpin) {
  PlateRig p = plateRig();
  const State s0 = p.state;
  const double h = 0.5 * p.model.dt;
  double mass = 0.0;
  Vec3 f1 = Vec3::Zero(), f2 = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    mass += s0.mass[i];
    f1 += kForces1[i];
    f2 += kForces2[i];
  }
  const Vec3 p0 = plateMomentum(s0);
  const Vec3 v_half = (p0 + h * f1) / mass;
  const Vec3 v_end = (mass * v_half + h * f2) / mass;
  plateStep(p);
  const State& s = p.state;
  const double v_scale = v_end.norm();
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((s.v[i] - v_end).norm(), 1e-12 * v_scale) << "element " << i;
    EXPECT_EQ(s.v[i], s.v[0]);  // identical, not merely close
    EXPECT_EQ(s.w[i].norm(), 0.0);
    // The drift at the first half kick's plate velocity, to a few ulps of |x| (~1e-18 m).
    EXPECT_LT((s.x[i] - s0.x[i] - p.model.dt * v_half).norm(), 1e-16);
  }
  const Vec3 dp = plateMomentum(s) - p0;
  const Vec3 dp_expected = h * (f1 + f2);
  EXPECT_LT((dp - dp_expected).norm(), 1e-12 * dp_expected.norm());
  // The interior grain moves by its own force and torque.
  const Vec3 v3 = s0.v[3] + (h / s0.mass[3]) * (kForces1[3] + kForces2[3]);
  EXPECT_LT((s.v[3] - v3).norm(), 1e-12 * v3.norm());
  const Vec3 w3 = s0.w[3] + (2.0 * h / s0.inertia[3]) * kTorque;
  EXPECT_LT((s.w[3] - w3).norm(), 1e-12 * w3.norm());

  // Without plate_rigid each element keeps its own velocity.
  PlateRig loose = plateRig();
  loose.model.boundary.plate_rigid = false;
  plateStep(loose);
  EXPECT_GT((loose.state.v[0] - loose.state.v[1]).norm(), 0.01);
}

// With the prescribed x velocity the plate's x velocity is the prescribed one; y and z follow the
// momentum formula, and the elements still move together without spin.
TEST(RigidPlate, PrescribedXVelocityOverridesOnlyX) {
  PlateRig p = plateRig();
  p.model.boundary.plate_prescribed_x = true;
  p.inputs.plate_velocity_x = 0.025;
  const State s0 = p.state;
  const double h = 0.5 * p.model.dt;
  double mass = 0.0;
  Vec3 f = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    mass += s0.mass[i];
    f += kForces1[i] + kForces2[i];
  }
  const Vec3 v_end = (plateMomentum(s0) + h * f) / mass;  // y and z only
  plateStep(p);
  const State& s = p.state;
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.v[i].x(), 0.025) << "element " << i;
    EXPECT_NEAR(s.v[i].y(), v_end.y(), 1e-12 * v_end.norm());
    EXPECT_NEAR(s.v[i].z(), v_end.z(), 1e-12 * v_end.norm());
    EXPECT_EQ(s.v[i], s.v[0]);
    EXPECT_EQ(s.w[i].norm(), 0.0);
    EXPECT_NEAR(s.x[i].x() - s0.x[i].x(), 0.025 * p.model.dt, 1e-15);
  }
  const Vec3 v3 = s0.v[3] + (h / s0.mass[3]) * (kForces1[3] + kForces2[3]);
  EXPECT_LT((s.v[3] - v3).norm(), 1e-12 * v3.norm());
}

// ---------------------------------------------------------------------------------------------
// 3. The u an element feels.

// A sphere straddling a cell face (and, second, a cell corner) with different cell pressures:
// with the pore-volume stage's pieces u is their volume-weighted mean, sum V_c u_c / sum V_c;
// without them (a default Workspace) the pressure of the centre's cell. addBoundaryLoads uses it.
TEST(ElementPorePressure, IsThePieceWeightedMeanOfItsCellsPressures) {
  const double w = 4e-3, r = 1e-3, a = 0.3e-3, p_c = 2e4;
  {
    Model m = closedBox(2, 1, 1, w);
    m.boundary.side_pressure = true;
    Inputs in;
    in.confining_pressure = p_c;
    State s;
    addParticle(s, Vec3(w - a, 2e-3, 2e-3), r, kQuartz, ElementType::kSideLow);  // centre in 0
    prepareState(s, 0);
    Workspace ws;
    initFluid(m, s, ws);
    s.fluid.pressure = {1000.0, 3000.0};
    const double v1 = sphereCapVolume(r, a), v0 = sphereVolume(r) - v1;
    const double expected = (v0 * 1000.0 + v1 * 3000.0) / (v0 + v1);
    EXPECT_GT(expected, 1100.0);  // the piece in cell 1 matters
    EXPECT_NEAR(elementPorePressure(m, s, ws, 0), expected, 1e-12 * expected);
    EXPECT_EQ(elementPorePressure(m, s, Workspace{}, 0), 1000.0);
    for (Vec3& f : s.force) f.setZero();
    addBoundaryLoads(m, s, ws, in);
    EXPECT_NEAR(s.force[0].y(), (p_c - expected) * kPi * r * r, 1e-12 * p_c * kPi * r * r);
  }
  {
    Model m = closedBox(2, 2, 2, w);
    State s;
    addParticle(s, Vec3(w + 0.2e-3, w - 0.5e-3, w + 0.7e-3), r, kQuartz);
    prepareState(s, 0);
    Workspace ws;
    initFluid(m, s, ws);
    const CellGrid& g = m.fluid.grid;
    double sum_vu = 0.0, sum_v = 0.0;
    for (int c = 0; c < g.count(); ++c) {
      s.fluid.pressure[c] = 500.0 * (c + 1);
      const double v = cellShare(g, s.x[0], r, c);
      sum_vu += v * s.fluid.pressure[c];
      sum_v += v;
    }
    const double expected = sum_vu / sum_v;
    EXPECT_NEAR(sum_v, sphereVolume(r), 1e-12 * sphereVolume(r));
    EXPECT_NEAR(elementPorePressure(m, s, ws, 0), expected, 1e-12 * expected);
    EXPECT_EQ(elementPorePressure(m, s, Workspace{}, 0),
              s.fluid.pressure[g.index(g.cellOf(s.x[0]))]);
  }
}

}  // namespace
}  // namespace qs::core
