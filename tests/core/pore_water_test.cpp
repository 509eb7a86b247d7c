// Pore water against theory: the undrained response of eq. 1 and flow between cells, 1-D
// pressure diffusion (both schemes) against the series solution, hydrostatic and seepage forces,
// periodic flow, the water balance and determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

#include "core/measure.h"
#include "core/particles.h"
#include "core/pore_water.h"
#include "core/rng.h"
#include "core/step.h"

namespace qs::core {
namespace {

constexpr double kPi = std::numbers::pi;

double sphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// A box region of nx x ny x nz cells of width w, origin 0, with the given periodic axes, water
// on, gravity down, no walls.
Model boxModel(int nx, int ny, int nz, double w, std::array<bool, 3> periodic) {
  Model m;
  m.domain.lo = Vec3::Zero();
  m.domain.hi = Vec3(nx * w, ny * w, nz * w);
  m.domain.periodic = periodic;
  m.fluid.enabled = true;
  m.fluid.grid.origin = Vec3::Zero();
  m.fluid.grid.width = Vec3::Constant(w);
  m.fluid.grid.n = Vec3i(nx, ny, nz);
  m.fluid.grid.periodic = periodic;
  m.n_threads = 1;
  return m;
}

// n grains of radius r scattered uniformly over the box [lo, hi] (they may overlap: the water
// tests need no contacts), from the seed.
void scatterGrains(State& s, int n, std::uint64_t seed, const Vec3& lo, const Vec3& hi, double r) {
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const Vec3 x(uniform(rng, lo.x(), hi.x()), uniform(rng, lo.y(), hi.y()),
                 uniform(rng, lo.z(), hi.z()));
    addParticle(s, x, r, 2650.0);
  }
}

// Advances only the water by h at fixed particles (time moves, the skeleton does not).
void advanceWater(const Model& m, State& s, Workspace& ws, double h) {
  s.time += h;
  computePoreVolumes(m, s, ws);
  updatePorePressure(m, s, ws);
}

// ---------------------------------------------------------------------------------------------
// Pore volumes.

TEST(PoreVolume, CellsShareEverySphereExactly) {
  Model m = boxModel(4, 3, 5, 4e-3, {true, false, false});
  State s;
  Rng rng(3);
  for (int i = 0; i < 60; ++i) {
    const Vec3 x(uniform(rng, 0, 16e-3), uniform(rng, -1e-3, 13e-3), uniform(rng, -1e-3, 21e-3));
    addParticle(s, x, uniform(rng, 0.5e-3, 2e-3), 2650.0);
  }
  Workspace ws;
  initFluid(m, s, ws);
  double solid = 0.0;
  for (double r : s.radius) solid += sphereVolume(r);
  const double pv = std::accumulate(s.fluid.pore_volume.begin(), s.fluid.pore_volume.end(), 0.0);
  const double v_grid = m.fluid.grid.count() * m.fluid.grid.cellVolume();
  // Parts poking out of the bounded y and z sides and across periodic x all stay counted.
  EXPECT_NEAR(v_grid - pv, solid, 1e-12 * v_grid);
}

// A sphere crossing a face: the exact pore volumes change by at most its cross-section times the
// displacement per move; the centre rule jumps by the whole sphere.
TEST(PoreVolume, ExactVolumesChangeSmoothlyAcrossAFace) {
  const double w = 4e-3, r = 1e-3;
  for (bool centre_rule : {false, true}) {
    Model m = boxModel(2, 1, 1, w, {false, false, false});
    m.fluid.centre_rule = centre_rule;
    State s;
    addParticle(s, Vec3(2.5e-3, 2e-3, 2e-3), r, 2650.0);
    Workspace ws;
    initFluid(m, s, ws);
    const double dx = 1e-5;
    double max_change = 0.0;
    double prev = s.fluid.pore_volume[0];
    for (int k = 0; k < 300; ++k) {
      s.x[0].x() += dx;
      computePoreVolumes(m, s, ws);
      max_change = std::max(max_change, std::fabs(s.fluid.pore_volume[0] - prev));
      prev = s.fluid.pore_volume[0];
    }
    if (centre_rule) {
      EXPECT_NEAR(max_change, sphereVolume(r), 1e-9 * sphereVolume(r));
    } else {
      EXPECT_LE(max_change, kPi * r * r * dx * (1.0 + 1e-6));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Particles driven into one cell of a closed, saturated grid.

TEST(PorePressure, DrivenParticlesRaisePressureByEwDeltaPvOverPvThenFlowEvensItOut) {
  const double w = 4e-3;
  Model m = boxModel(3, 1, 1, w, {false, false, false});
  m.fluid.bulk_modulus = 2.2e9;
  m.fluid.permeability = Vec3::Constant(1e-9);  // relaxation time ~0.07 s: undrained while driven
  State s;
  // Two spheres in the outer cells, driven into the middle cell.
  addParticle(s, Vec3(1.0e-3, 2e-3, 2e-3), 0.9e-3, 2650.0);
  addParticle(s, Vec3(11.0e-3, 2e-3, 2e-3), 0.9e-3, 2650.0);
  Workspace ws;
  initFluid(m, s, ws);
  const double w0 = totalWaterVolume(s.fluid);
  const double pv0 = s.fluid.pore_volume[1];
  const double h = 1e-6, speed = 40.0;  // m/s: 4 mm in 100 steps of 1 us
  for (int k = 0; k < 100; ++k) {
    s.x[0].x() += speed * h;
    s.x[1].x() -= speed * h;
    advanceWater(m, s, ws, h);
    EXPECT_NEAR(totalWaterVolume(s.fluid), w0, 1e-15 * w0);
  }
  const double pv = s.fluid.pore_volume[1];
  const double expected = m.fluid.bulk_modulus * (pv0 - pv) / pv;
  ASSERT_GT(pv0 - pv, 0.01 * pv0);
  EXPECT_NEAR(s.fluid.pressure[1], expected, 0.01 * expected);
  EXPECT_LT(s.fluid.pressure[0], 0.0);  // the cells they left are sucked
  // Held still, flow evens the pressures out (here to zero: the grid's pore volume is unchanged).
  for (int k = 0; k < 400; ++k) {
    advanceWater(m, s, ws, 1e-3);
    EXPECT_NEAR(totalWaterVolume(s.fluid), w0, 1e-15 * w0);
  }
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.fluid.pressure[c], 0.0, 1e-4 * expected);
  EXPECT_NEAR(waterBalanceError(s.fluid), 0.0, 1e-15 * w0);
}

// ---------------------------------------------------------------------------------------------
// 1-D pressure diffusion (Terzaghi): a column drained at the top, closed at the bottom, uniform
// initial excess pressure u0, frozen skeleton. With c_v = K E_w / (gamma_w n) and Z the depth below
// the drained face over H,
//   u/u0 = sum_m (2/M) sin(M Z) exp(-M^2 T_v),  M = pi (2m+1)/2,  T_v = c_v t / H^2,
//   U = 1 - sum_m (2/M^2) exp(-M^2 T_v).

double seriesPressure(double depth, double tv) {
  double u = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double mm = kPi * (2 * k + 1) / 2.0;
    u += 2.0 / mm * std::sin(mm * depth) * std::exp(-mm * mm * tv);
  }
  return u;
}

double seriesDegree(double tv) {
  double s = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double mm = kPi * (2 * k + 1) / 2.0;
    s += 2.0 / (mm * mm) * std::exp(-mm * mm * tv);
  }
  return 1.0 - s;
}

struct Column {
  Model model;
  State state;
  double porosity = 0.0;
  double cv = 0.0;  // m^2/s
  double height = 0.0;
};

// nz cells of width w, one frozen sphere of radius r at each cell centre, real water.
Column frozenColumn(int nz, double w, double r) {
  Column col;
  col.model = boxModel(1, 1, nz, w, {false, false, false});
  Model& m = col.model;
  m.boundary.fixed.fill(true);  // the skeleton does not move
  m.contact.stiffness = StiffnessRule::kDirect;
  m.fluid.faces[5].condition = FaceCondition::kDrained;
  for (int l = 0; l < nz; ++l) addParticle(col.state, m.fluid.grid.centre(0, 0, l), r, 2650.0);
  prepareState(col.state, 0);
  col.porosity = 1.0 - sphereVolume(r) / m.fluid.grid.cellVolume();
  col.height = nz * w;
  col.cv = m.fluid.permeability.z() * m.fluid.bulk_modulus /
           (waterUnitWeight(m) * col.porosity);
  return col;
}

void checkConsolidation(FluidModel::Scheme scheme) {
  const int nz = 40;
  Column col = frozenColumn(nz, 4e-3, 1.6e-3);
  Model& m = col.model;
  m.fluid.scheme = scheme;
  const double t_ref = col.height * col.height / col.cv;  // time of T_v = 1, s
  m.dt = 2.5e-4 * t_ref;                                 // real water, real sand: ~2e-7 s
  State& s = col.state;
  Workspace ws;
  initFluid(m, s, ws);
  const double u0 = 1.0e4;
  for (int c = 0; c < nz; ++c) setCellPressure(m.fluid, s.fluid, c, u0);
  resetWaterBalance(s.fluid);
  std::int64_t done = 0;
  for (double tv : {0.05, 0.2, 0.5, 1.0}) {
    const auto target = static_cast<std::int64_t>(std::llround(tv / 2.5e-4));
    advance(m, s, ws, target - done);
    done = target;
    double max_err = 0.0, mean = 0.0;
    for (int l = 0; l < nz; ++l) {
      const double depth = (col.height - (l + 0.5) * 4e-3) / col.height;
      const double u = s.fluid.pressure[l] / u0;
      max_err = std::max(max_err, std::fabs(u - seriesPressure(depth, tv)));
      mean += u / nz;
    }
    EXPECT_LT(max_err, 0.03) << "profile at T_v = " << tv;
    EXPECT_NEAR(1.0 - mean, seriesDegree(tv), 0.03) << "degree of dissipation at T_v = " << tv;
    EXPECT_NEAR(waterBalanceError(s.fluid), 0.0, 1e-14 * totalWaterVolume(s.fluid));
  }
  EXPECT_EQ(s.x[0], m.fluid.grid.centre(0, 0, 0));  // frozen
}

// The implicit solve's tiles (pore_workspace.h): they cover the grid once, and tiles that meet
// through a face, across a periodic seam too, differ in colour (the sweeps of one colour must
// not read each other): red and black, both in use where there is more than one tile, and an
// even number of tiles (or one) across a periodic axis.
TEST(PressureTiles, CoverTheGridOnceAndNeighbourTilesDifferInColour) {
  struct Case {
    Vec3i n;
    std::array<bool, 3> periodic;
  };
  // Odd and even tile counts across periodic and bounded axes, a tile across a whole axis.
  for (const Case& k : {Case{{50, 20, 13}, {true, false, false}},
                        Case{{24, 17, 8}, {true, true, false}},
                        Case{{17, 9, 25}, {true, true, true}},
                        Case{{8, 3, 40}, {true, false, true}}}) {
    CellGrid g;
    g.n = k.n;
    g.width = Vec3::Constant(1e-3);
    g.periodic = k.periodic;
    const std::vector<CellBox> tiles = pressureTiles(g);
    const std::vector<int> colour = pressureTileColours(g);
    ASSERT_EQ(colour.size(), tiles.size());
    std::vector<int> tile_of(g.count(), -1);
    for (std::size_t t = 0; t < tiles.size(); ++t) {
      for (int a = 0; a < 3; ++a) EXPECT_LE(tiles[t].hi[a] - tiles[t].lo[a], 2 * kTileEdge);
      for (int z = tiles[t].lo.z(); z < tiles[t].hi.z(); ++z) {
        for (int y = tiles[t].lo.y(); y < tiles[t].hi.y(); ++y) {
          for (int x = tiles[t].lo.x(); x < tiles[t].hi.x(); ++x) {
            int& o = tile_of[g.index(Vec3i(x, y, z))];
            EXPECT_EQ(o, -1);
            o = static_cast<int>(t);
          }
        }
      }
    }
    EXPECT_EQ(std::count(tile_of.begin(), tile_of.end(), -1), 0);
    const int n_colours = *std::max_element(colour.begin(), colour.end()) + 1;
    EXPECT_EQ(n_colours, tiles.size() > 1 ? 2 : 1);
    for (int c = 0; c < n_colours; ++c) EXPECT_NE(std::count(colour.begin(), colour.end(), c), 0);
    for (int a = 0; a < 3; ++a) {
      std::set<int> starts;
      for (const CellBox& b : tiles) starts.insert(b.lo[a]);
      if (g.periodic[a] && starts.size() > 1) EXPECT_EQ(starts.size() % 2, 0u) << "axis " << a;
    }
    for (int c = 0; c < g.count(); ++c) {
      const Vec3i p = g.cell(c);
      for (int a = 0; a < 3; ++a) {
        Vec3i q = p;
        q[a] += 1;
        if (q[a] == g.n[a]) {
          if (!g.periodic[a]) continue;
          q[a] = 0;
        }
        const int t = tile_of[c], u = tile_of[g.index(q)];
        if (t != u) EXPECT_NE(colour[t], colour[u]) << "tiles " << t << " and " << u;
      }
    }
  }
}

// One implicit step on a grid of several tiles a side, periodic across three tile widths (two
// tiles: the second 12 cells long) and drained on top, from a blob of excess water in sand,
// under the stopping rule (tolerance, Pa; most iterations); with the water before the step and
// the mismatch the solution it stopped at leaves, max_c |b - A u|_c E_w/PV_c, computed here
// anew from the matrix it was given.
struct BlobStep {
  Model m;
  State s;
  Workspace ws;
  double water0 = 0.0, mismatch = 0.0;
};
BlobStep blobStep(double tolerance, int cap) {
  BlobStep b{boxModel(20, 12, 10, 4e-3, {true, false, false}), State{}, Workspace{}};
  Model& m = b.m;
  m.fluid.bulk_modulus = 2.2e9;
  m.fluid.permeability = Vec3::Constant(1e-4);
  m.fluid.faces[5].condition = FaceCondition::kDrained;
  m.fluid.solver_tolerance = tolerance;
  m.fluid.solver_max_iterations = cap;
  scatterGrains(b.s, 3000, 3, Vec3::Zero(), m.domain.hi, 1.0e-3);
  initFluid(m, b.s, b.ws);
  for (int c = 0; c < m.fluid.grid.count(); ++c) {
    const Vec3i p = m.fluid.grid.cell(c);
    setCellPressure(m.fluid, b.s.fluid, c, 2e4 * std::exp(-(p - Vec3i(10, 6, 5)).squaredNorm() / 8.0));
  }
  b.water0 = totalWaterVolume(b.s.fluid);
  advanceWater(m, b.s, b.ws, 1e-4);
  const FluidWorkspace& fw = b.ws.fluid;
  for (int c = 0; c < m.fluid.grid.count(); ++c) {
    double ax = fw.diagonal[c] * fw.solution[c];
    for (int k = 0; k < 6; ++k) ax -= fw.coupling[k][c] * fw.solution[fw.neighbour[k][c]];
    b.mismatch = std::max(b.mismatch, std::abs(fw.rhs[c] - ax) * m.fluid.bulk_modulus / b.s.fluid.pore_volume[c]);
  }
  return b;
}

// The solution the CG stops at solves the step's system to its tolerance, the matrix is
// symmetric bit for bit, and the water is conserved.
TEST(PorePressure, SolveInTilesMeetsItsToleranceOnTheWholeSystem) {
  const BlobStep b = blobStep(1e-3, 5000);
  const FluidWorkspace& fw = b.ws.fluid;
  EXPECT_GT(fw.last_iterations, 0);
  EXPECT_LT(fw.last_iterations, 60);
  double symmetry = 0.0;
  for (int c = 0; c < b.m.fluid.grid.count(); ++c) {
    for (int k = 0; k < 6; ++k) {
      const int d = fw.neighbour[k][c];
      if (fw.face_of[k][c] >= 0) {
        symmetry = std::max(symmetry, std::abs(fw.coupling[k][c] - fw.coupling[k ^ 1][d]));
      }
    }
  }
  EXPECT_EQ(symmetry, 0.0);
  EXPECT_LE(b.mismatch, b.m.fluid.solver_tolerance);
  EXPECT_NEAR(totalWaterVolume(b.s.fluid), b.water0 + b.s.fluid.boundary_inflow, 1e-15 * b.water0);
}

// The same step under the scenario's stopping rule (water.solver_tolerance and
// water.solver_max_iterations): a looser tolerance stops sooner, still within it; a cap short of
// the tolerance stops there and says so; the water is conserved exactly either way (each face's
// volume leaves one cell and enters the other: only the sum over the 2400 cells' volumes rounds,
// by far less than 2400 ulps of it).
TEST(PorePressure, SolveStopsAtItsToleranceOrItsCapAndSaysWhich) {
  const BlobStep tight = blobStep(1e-3, 5000), loose = blobStep(10.0, 5000), capped = blobStep(1e-3, 2);
  for (const BlobStep* b : {&tight, &loose, &capped}) {
    EXPECT_NEAR(totalWaterVolume(b->s.fluid), b->water0 + b->s.fluid.boundary_inflow, 1e-14 * b->water0);
  }
  EXPECT_FALSE(tight.ws.fluid.last_solve_capped);
  EXPECT_EQ(tight.ws.fluid.capped_steps, 0);
  EXPECT_LE(tight.mismatch, 1e-3);
  EXPECT_FALSE(loose.ws.fluid.last_solve_capped);
  EXPECT_LE(loose.mismatch, 10.0);
  EXPECT_LT(loose.ws.fluid.last_iterations, tight.ws.fluid.last_iterations);
  EXPECT_TRUE(capped.ws.fluid.last_solve_capped);
  EXPECT_EQ(capped.ws.fluid.capped_steps, 1);
  EXPECT_EQ(capped.ws.fluid.last_iterations, 2);
  EXPECT_GT(capped.mismatch, 1e-3);
}

TEST(PorePressure, OneDimensionalDiffusionImplicitMatchesSeries) {
  checkConsolidation(FluidModel::Scheme::kImplicit);
}

TEST(PorePressure, OneDimensionalDiffusionExplicitMatchesSeries) {
  checkConsolidation(FluidModel::Scheme::kExplicit);
}

// Real water and real sand at DEM steps of 1e-6 and 1e-5 s (far beyond the explicit limit, ~1e-7
// s here): the implicit solve stays monotone and bounded, the explicit one sub-cycles to stay so.
TEST(PorePressure, StableForRealWaterAtDemSteps) {
  for (double dt : {1e-6, 1e-5}) {
    for (auto scheme : {FluidModel::Scheme::kImplicit, FluidModel::Scheme::kExplicit}) {
      Column col = frozenColumn(20, 4e-3, 1.6e-3);
      col.model.dt = dt;
      col.model.fluid.scheme = scheme;
      Workspace ws;
      initFluid(col.model, col.state, ws);
      for (int c = 0; c < 20; ++c) setCellPressure(col.model.fluid, col.state.fluid, c, 1e4);
      double prev_max = 1e4;
      for (int k = 0; k < 50; ++k) {
        advance(col.model, col.state, ws, 1);
        const auto& u = col.state.fluid.pressure;
        const double hi = *std::max_element(u.begin(), u.end());
        const double lo = *std::min_element(u.begin(), u.end());
        EXPECT_LE(hi, prev_max * (1 + 1e-9)) << dt;
        EXPECT_GE(lo, -1e-6 * 1e4) << dt;
        prev_max = hi;
      }
      if (scheme == FluidModel::Scheme::kExplicit) {
        EXPECT_GT(ws.fluid.last_iterations, 1);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Forces.

// Steady upward seepage through a fixed column (random grain sizes, Kozeny-Carman on so that K
// varies from cell to cell): the water's force on the skeleton beyond buoyancy is i gamma_w V.
TEST(PoreForce, SteadySeepageForceIsGradientTimesUnitWeightTimesVolume) {
  const int nz = 12;
  const double w = 4e-3;
  Column col = frozenColumn(nz, w, 1.0e-3);
  Model& m = col.model;
  m.fluid.kozeny_carman = true;
  State s;
  Rng rng(11);
  for (int l = 0; l < nz; ++l) {
    for (int k = 0; k < 3; ++k) {
      const Vec3 x(uniform(rng, 1.3e-3, 2.7e-3), uniform(rng, 1.3e-3, 2.7e-3),
                   l * w + uniform(rng, 0.0, w));
      addParticle(s, x, uniform(rng, 1.0e-3, 1.3e-3), 2650.0);
    }
  }
  prepareState(s, 0);
  const double u_base = 2000.0;  // Pa of excess pressure at the base: i = u_base/(gamma_w H)
  m.fluid.faces[4].condition = FaceCondition::kPressureHistory;
  m.fluid.faces[4].times = {0.0, 1e-3};
  m.fluid.faces[4].values = {0.0, u_base};
  m.dt = 1e-4;
  Workspace ws;
  initFluid(m, s, ws);
  advance(m, s, ws, 200);  // ~100 consolidation times: steady
  // The fluid force alone: evaluate it on a cleared force array, remove buoyancy.
  std::fill(s.force.begin(), s.force.end(), Vec3::Zero());
  addFluidForces(m, s, ws);
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    total += s.force[i] + m.fluid.density * sphereVolume(s.radius[i]) * m.gravity;
  }
  const double gamma_w = waterUnitWeight(m);
  const double height = nz * w;
  const double i_grad = u_base / (gamma_w * height);
  const double expected = i_grad * gamma_w * height * w * w;  // i gamma_w V_total, upward
  EXPECT_NEAR(total.z(), expected, 0.02 * expected);
  EXPECT_NEAR(total.x(), 0.0, 1e-9 * expected);
  EXPECT_NEAR(total.y(), 0.0, 1e-9 * expected);
  // The measurement of the same force (the history's seepage_force) sums the same terms.
  EXPECT_NEAR((excessWaterForce(m, s, ws) - total).norm(), 0.0, 1e-12 * expected);
  // Steady: what enters at the base leaves at the top.
  const int top = nz - 1;
  EXPECT_NEAR(s.fluid.low_face_flow[2][0], s.fluid.face_flow[2][top],
              1e-6 * s.fluid.face_flow[2][top]);
  EXPECT_GT(s.fluid.face_flow[2][top], 0.0);
}

// A settled, laterally periodic column in still water: the base carries the buoyant weight.
TEST(PoreForce, SettledColumnLoadsItsBaseWithItsBuoyantWeight) {
  const double w = 4e-3, r = 1.0e-3;
  Model m = boxModel(4, 4, 6, w, {true, true, false});
  m.domain.hi.z() = 6 * w;
  m.contact.stiffness = StiffnessRule::kDirect;
  m.contact.damping = DampingRule::kPerMass;
  m.contact.kn = 634.0;
  m.contact.kt = 2.0 / 7.0 * 634.0;
  m.contact.damping_normal = 4605.0;
  m.contact.damping_tangential = 0.5 * 4605.0;
  m.contact.friction = 0.5;
  m.contact.wall_friction = 0.5;
  m.dt = 1e-5;
  Wall floor;
  floor.normal = Vec3::UnitZ();
  m.walls = {floor};
  m.fluid.faces[5].condition = FaceCondition::kDrained;
  // As the seed's packing: a larger permeability lets the grains settle through the water fast
  // (they sink at about K (G_s - 1)(1 - n), ~0.1 m/s here; ~1e-4 m/s with real sand's K).
  m.fluid.permeability = Vec3::Constant(0.1);
  State s;
  Rng rng(21);
  for (int l = 0; l < 4; ++l) {
    for (int k = 0; k < 7; ++k) {
      for (int j = 0; j < 7; ++j) {
        const Vec3 x((j + 0.5) * 16e-3 / 7 + uniform(rng, -1e-4, 1e-4),
                     (k + 0.5) * 16e-3 / 7 + uniform(rng, -1e-4, 1e-4), r + 1e-4 + l * 2.3e-3);
        addParticle(s, x, r * uniform(rng, 0.9, 1.0), 2650.0);
      }
    }
  }
  prepareState(s, m.walls.size());
  Workspace ws;
  initFluid(m, s, ws);
  evaluateForces(m, s, ws);
  advance(m, s, ws, 40000);  // 0.4 s
  ASSERT_LT(kineticEnergy(s), 1e-9);  // at rest (the dry column stops at ~1e-11 J)
  double u_max = 0.0;
  for (double u : s.fluid.pressure) u_max = std::max(u_max, std::fabs(u));
  // The base force, measured at the contacts: the wall's normal spring k_n * overlap.
  double base = 0.0, buoyant = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    base += m.contact.kn * std::max(0.0, s.radius[i] - s.x[i].z());
    buoyant += (s.mass[i] - m.fluid.density * sphereVolume(s.radius[i])) * m.gravity.norm();
  }
  const double area = 16e-3 * 16e-3;
  EXPECT_LT(u_max, 1e-3 * buoyant / area);  // no excess pressure left
  EXPECT_NEAR(base, buoyant, 0.03 * buoyant);
}

// ---------------------------------------------------------------------------------------------
// Boundaries, sources, balance.

TEST(PoreBoundary, PeriodicXFlowLeavesThePlusFaceAndEntersTheMinusFace) {
  const double w = 4e-3;
  Model m = boxModel(4, 1, 1, w, {true, false, false});
  State s;
  addParticle(s, Vec3(0.3e-3, 2e-3, 2e-3), 1.0e-3, 2650.0);  // straddles x = 0: cells 0 and 3
  Workspace ws;
  initFluid(m, s, ws);
  EXPECT_NEAR(4 * m.fluid.grid.cellVolume() -
                  std::accumulate(s.fluid.pore_volume.begin(), s.fluid.pore_volume.end(), 0.0),
              sphereVolume(1.0e-3), 1e-12 * sphereVolume(1.0e-3));
  EXPECT_LT(s.fluid.pore_volume[3], m.fluid.grid.cellVolume());
  setCellPressure(m.fluid, s.fluid, 3, 1e4);
  resetWaterBalance(s.fluid);
  const double total0 = totalWaterVolume(s.fluid);
  const std::vector<double> before = s.fluid.water_volume;
  const double h = 1e-7;
  advanceWater(m, s, ws, h);
  const auto& q = s.fluid.face_flow[0];  // across +x faces, m^3/s
  EXPECT_GT(q[3], 0.0);                  // out of cell 3's +x face ...
  EXPECT_NEAR(s.fluid.water_volume[0] - before[0], h * (q[3] - q[0]), 1e-14 * before[0]);
  EXPECT_GT(s.fluid.pressure[0], 0.0);   // ... into cell 0
  EXPECT_NEAR(totalWaterVolume(s.fluid), total0, 1e-15 * total0);
  EXPECT_EQ(s.fluid.boundary_inflow, 0.0);
  for (int k = 0; k < 1000; ++k) advanceWater(m, s, ws, 1e-4);
  EXPECT_NEAR(totalWaterVolume(s.fluid), total0, 1e-15 * total0);
  EXPECT_NEAR(s.fluid.pressure[0], s.fluid.pressure[2], 1e-6 * 1e4);  // the ring is even
}

// The same column fed through an inflow base at the volume rate q that a base pressure u_base
// would drive (steady Darcy flow: q = K A u_base / (gamma_w H)): the seepage force is i gamma_w V
// again, the bottom cell's gradient included (it is the one the inflow needs, q/(K A) gamma_w,
// not the half a closed face would give).
TEST(PoreForce, InflowBaseGivesTheSeepageForceOfItsGradient) {
  const int nz = 12;
  const double w = 4e-3, r = 1.2e-3;
  Column col = frozenColumn(nz, w, r);
  Model& m = col.model;
  const double gamma_w = waterUnitWeight(m);
  const double i_grad = 0.8, k = m.fluid.permeability.z();
  const double q = k * i_grad * w * w;  // m^3/s through the base
  m.fluid.faces[4].condition = FaceCondition::kInflowHistory;
  m.fluid.faces[4].times = {0.0};
  m.fluid.faces[4].values = {q};
  m.dt = 1e-4;
  State& s = col.state;
  Workspace ws;
  initFluid(m, s, ws);
  advance(m, s, ws, 200);
  std::fill(s.force.begin(), s.force.end(), Vec3::Zero());
  addFluidForces(m, s, ws);
  Vec3 total = Vec3::Zero();
  for (std::size_t i = 0; i < s.size(); ++i) {
    total += s.force[i] + m.fluid.density * sphereVolume(s.radius[i]) * m.gravity;
  }
  const double expected = i_grad * gamma_w * nz * w * w * w;
  EXPECT_NEAR(total.z(), expected, 1e-6 * expected);
  // To the few parts in 1e6 by which the column is not yet quite steady.
  EXPECT_NEAR(ws.fluid.gradient[0].z(), ws.fluid.gradient[nz / 2].z(), 1e-5 * i_grad * gamma_w);
  EXPECT_NEAR(ws.fluid.gradient[0].z(), -i_grad * gamma_w, 1e-5 * i_grad * gamma_w);
  EXPECT_NEAR(s.fluid.face_flow[2][nz - 1], q, 1e-6 * q);  // steady: out at the top what came in
}

TEST(PoreBoundary, PressureHistoryAndSourceCloseTheWaterBalance) {
  for (auto scheme : {FluidModel::Scheme::kImplicit, FluidModel::Scheme::kExplicit}) {
    Model m = boxModel(3, 3, 4, 4e-3, {false, false, false});
    m.fluid.scheme = scheme;
    m.fluid.faces[4].condition = FaceCondition::kPressureHistory;
    m.fluid.faces[4].times = {0.0, 2e-3, 4e-3};
    m.fluid.faces[4].values = {0.0, 500.0, -200.0};
    m.fluid.faces[5].condition = FaceCondition::kDrained;
    m.fluid.sources = {windowSource(Vec3i(1, 1, 1), 2e-9, 1e-3, 3e-3)};
    State s;
    scatterGrains(s, 30, 4, Vec3::Zero(), Vec3(12e-3, 12e-3, 16e-3), 1.0e-3);
    Workspace ws;
    initFluid(m, s, ws);
    double max_err = 0.0;
    for (int k = 0; k < 500; ++k) {
      for (auto& x : s.x) x += Vec3(1e-7, -2e-7, 3e-7);  // a skeleton on the move
      advanceWater(m, s, ws, 1e-5);
      max_err = std::max(max_err, std::fabs(waterBalanceError(s.fluid)));
    }
    EXPECT_NEAR(s.fluid.source_inflow, 2e-9 * 2e-3, 1e-12 * 4e-12);
    EXPECT_NE(s.fluid.boundary_inflow, 0.0);
    EXPECT_LT(max_err, 1e-12 * totalWaterVolume(s.fluid));  // round-off of ~1e5 updates
    EXPECT_DOUBLE_EQ(facePressure(m.fluid.faces[4], 3e-3), 150.0);
  }
}

// A history is linear between its points, held outside them, and steps where two points share a
// time (the later value from that time on); its integral is exact for that function.
TEST(PoreBoundary, HistoriesInterpolateHoldStepAndIntegrateExactly) {
  const std::vector<double> t = {1.0, 2.0, 2.0, 4.0}, v = {10.0, 30.0, -5.0, 15.0};
  EXPECT_EQ(historyValue(t, v, 0.0), 10.0);   // held before
  EXPECT_EQ(historyValue(t, v, 1.5), 20.0);   // linear
  EXPECT_EQ(historyValue(t, v, 2.0), -5.0);   // the step's later value
  EXPECT_EQ(historyValue(t, v, 3.0), 5.0);
  EXPECT_EQ(historyValue(t, v, 9.0), 15.0);   // held after
  EXPECT_EQ(historyValue({}, {}, 1.0), 0.0);  // none: zero
  // Over [0, 5]: 10 (held) + 20 (ramp 10 -> 30) + 10 (ramp -5 -> 15) + 15 (held) = 55.
  EXPECT_NEAR(historyIntegral(t, v, 0.0, 5.0), 55.0, 1e-12);
  // Pieces add up to the whole, across the step and the holds.
  double sum = 0.0;
  for (double a = -0.5; a < 5.0; a += 0.25) sum += historyIntegral(t, v, a, a + 0.25);
  EXPECT_NEAR(sum, historyIntegral(t, v, -0.5, 5.0), 1e-12);
  // Within a ramp: the trapezoid. Empty or reversed spans: nothing.
  EXPECT_NEAR(historyIntegral(t, v, 2.5, 3.5), 5.0, 1e-12);
  EXPECT_EQ(historyIntegral(t, v, 3.0, 3.0), 0.0);
  EXPECT_EQ(historyIntegral(t, v, 3.0, 2.0), 0.0);
  // A window source delivers rate * overlap exactly.
  const WaterSource w = windowSource(Vec3i::Zero(), 2e-9, 1e-3, 3e-3);
  EXPECT_EQ(historyIntegral(w.times, w.rates, 0.0, 2e-3), 2e-9 * 1e-3);
  EXPECT_EQ(historyIntegral(w.times, w.rates, 3e-3, 9e-3), 0.0);
  EXPECT_EQ(historyValue(w.times, w.rates, 1e-3), 2e-9);
}

// A closed box of fixed grains at a uniform excess pressure u0 with one face drained at u_b:
// the water drains to the face's pressure everywhere, and what left is exactly the excess the
// water held, sum_c PV_c (u0 - u_b)/E_w (W = PV (1 + u/E_w)); the balance closes to round-off.
// A pressure history on another face then fills the box to its final value the same way.
TEST(PoreBoundary, DrainedAndPressureFacesBringTheBoxToTheirPressureMovingItsExcessWater) {
  for (auto scheme : {FluidModel::Scheme::kImplicit, FluidModel::Scheme::kExplicit}) {
    Model m = boxModel(3, 3, 3, 4e-3, {false, false, false});
    m.fluid.scheme = scheme;
    m.boundary.fixed.fill(true);
    State s;
    scatterGrains(s, 40, 7, Vec3::Constant(1e-3), Vec3::Constant(11e-3), 0.9e-3);
    Workspace ws;
    initFluid(m, s, ws);
    const double u0 = 5000.0, u_b = 1000.0, e_w = m.fluid.bulk_modulus;
    for (int c = 0; c < m.fluid.grid.count(); ++c) setCellPressure(m.fluid, s.fluid, c, u0);
    resetWaterBalance(s.fluid);
    const double pv = std::accumulate(s.fluid.pore_volume.begin(), s.fluid.pore_volume.end(), 0.0);
    m.fluid.faces[3].condition = FaceCondition::kDrained;  // +y
    m.fluid.faces[3].values = {u_b};
    for (int k = 0; k < 400; ++k) advanceWater(m, s, ws, 1e-6);  // ~100 diffusion times
    // To the solver's tolerance (1 mPa, a few parts in 1e7 of the 4 kPa that drained).
    for (double u : s.fluid.pressure) EXPECT_NEAR(u, u_b, 2e-3);
    const double out = pv * (u0 - u_b) / e_w;
    EXPECT_NEAR(s.fluid.boundary_inflow, -out, 1e-6 * out);
    // Round-off of the ~1e5 (explicit: sub-stepped) updates of W.
    EXPECT_NEAR(waterBalanceError(s.fluid), 0.0, 1e-12 * totalWaterVolume(s.fluid));
    // The drained face closes; the base follows a history to 3000 Pa and holds it.
    m.fluid.faces[3] = FaceBoundary{};
    m.fluid.faces[4].condition = FaceCondition::kPressureHistory;
    m.fluid.faces[4].times = {s.time, s.time + 1e-4};
    m.fluid.faces[4].values = {u_b, 3000.0};
    for (int k = 0; k < 500; ++k) advanceWater(m, s, ws, 1e-6);
    for (double u : s.fluid.pressure) EXPECT_NEAR(u, 3000.0, 2e-3);
    const double in = pv * (3000.0 - u_b) / e_w;
    EXPECT_NEAR(s.fluid.boundary_inflow, in - out, 1e-6 * out);
    EXPECT_NEAR(waterBalanceError(s.fluid), 0.0, 1e-12 * totalWaterVolume(s.fluid));
  }
}

// An inflow face delivers its history's volume exactly, shared by the cells of its layer (their
// face-flow records say so), and counted as boundary inflow; closed elsewhere, the box's
// pressure rises by E_w times that volume over its pore volume once the flow has evened it out.
// Two sources with histories add theirs, counted apart.
TEST(PoreBoundary, InflowFaceAndSourcesDeliverTheirHistoriesExactly) {
  for (auto scheme : {FluidModel::Scheme::kImplicit, FluidModel::Scheme::kExplicit}) {
    Model m = boxModel(2, 3, 4, 4e-3, {false, false, false});
    m.fluid.scheme = scheme;
    m.boundary.fixed.fill(true);
    FaceBoundary& base = m.fluid.faces[4];
    base.condition = FaceCondition::kInflowHistory;
    base.times = {0.0, 1e-4, 2e-4, 2e-4};
    base.values = {0.0, 6e-9, 6e-9, 0.0};  // ramp, hold, stop: 0.3e-12 + 0.6e-12 m^3
    WaterSource a, b;
    a.cell = Vec3i(0, 0, 3);
    a.times = {0.0, 1e-4, 1e-4};
    a.rates = {1e-9, -1e-9, 0.0};  // in, then out, then none: nothing in all, not zero on the way
    b.cell = Vec3i(1, 2, 1);
    b.times = {5e-5, 5e-5, 1.5e-4, 1.5e-4};
    b.rates = {0.0, 2e-9, 2e-9, 0.0};  // 0.2e-12 m^3
    m.fluid.sources = {a, b};
    State s;
    scatterGrains(s, 30, 9, Vec3::Constant(1e-3), Vec3(7e-3, 11e-3, 15e-3), 0.9e-3);
    Workspace ws;
    initFluid(m, s, ws);
    const double pv = std::accumulate(s.fluid.pore_volume.begin(), s.fluid.pore_volume.end(), 0.0);
    const double face_in = 0.5 * 1e-4 * 6e-9 + 1e-4 * 6e-9, source_in = 1e-4 * 2e-9;
    advanceWater(m, s, ws, 3e-5);  // during the ramp: each base cell takes a sixth
    const double q = 0.5 * (0.0 + 6e-9 * 0.3) / 6.0;  // mean rate over [0, 3e-5] per cell, m^3/s
    for (int c = 0; c < 6; ++c) EXPECT_NEAR(s.fluid.low_face_flow[2][c], q, 1e-9 * q) << c;
    EXPECT_EQ(s.fluid.low_face_flow[2][6], 0.0);  // the layer above takes none through the face
    for (int k = 0; k < 370; ++k) advanceWater(m, s, ws, 1e-6);  // to 4e-4 s, past the stops
    EXPECT_NEAR(s.fluid.boundary_inflow, face_in, 1e-12 * face_in);
    EXPECT_NEAR(s.fluid.source_inflow, source_in, 1e-12 * face_in);
    EXPECT_NEAR(waterBalanceError(s.fluid), 0.0, 1e-12 * totalWaterVolume(s.fluid));
    const double du = m.fluid.bulk_modulus * (face_in + source_in) / pv;  // ~80 Pa
    for (double u : s.fluid.pressure) EXPECT_NEAR(u, du, 1e-4 * du);
  }
}

// ---------------------------------------------------------------------------------------------
// Determinism: 1 and 2 threads give the same bits; a fresh workspace continues bit for bit.

State runBed(int threads, bool fresh_workspace_halfway) {
  Model m = boxModel(4, 4, 4, 4e-3, {true, true, false});
  m.n_threads = threads;
  m.contact.stiffness = StiffnessRule::kDirect;
  m.contact.kn = 634.0;
  m.contact.kt = 181.0;
  Wall floor;
  m.walls = {floor};
  m.fluid.faces[5].condition = FaceCondition::kDrained;
  m.fluid.kozeny_carman = true;
  State s;
  Rng rng(8);
  for (int i = 0; i < 150; ++i) {
    addParticle(s, Vec3(uniform(rng, 0, 16e-3), uniform(rng, 0, 16e-3), uniform(rng, 1e-3, 15e-3)),
                uniform(rng, 0.7e-3, 1.0e-3), 2650.0);
  }
  prepareState(s, 1);
  Workspace ws;
  initFluid(m, s, ws);
  evaluateForces(m, s, ws);
  advance(m, s, ws, 300);
  if (fresh_workspace_halfway) ws = Workspace{};
  advance(m, s, ws, 300);
  return s;
}

TEST(PoreDeterminism, ThreadsAndFreshWorkspaceGiveTheSameBits) {
  const State a = runBed(1, false);
  const State b = runBed(2, false);
  const State c = runBed(2, true);
  EXPECT_EQ(stateHash(a), stateHash(b));
  EXPECT_EQ(stateHash(a), stateHash(c));
  EXPECT_EQ(a.fluid.pressure, b.fluid.pressure);
  EXPECT_EQ(a.fluid.water_volume, b.fluid.water_volume);
  EXPECT_EQ(a.fluid.pressure, c.fluid.pressure);
  EXPECT_EQ(a.fluid.water_volume, c.fluid.water_volume);
}

}  // namespace
}  // namespace qs::core
