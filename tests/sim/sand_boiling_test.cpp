// Sand boiling (seed Figs. 9-11), reduced for the suite: the demo specimen (576 elements, 4x4x4
// cells), injection into cell (2,2,2) with K_z raised ten times, top drained. Checks that the
// excess pressure is highest in the injection cell, positive over the column above it and raised by the injection, that the elements
// above the injection move up (more than the others), and that more water leaves the injection
// cell upward than sideways.
#include <gtest/gtest.h>

#include <cmath>

#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/simulation.h"
#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

// The scenario's stopping rule of the pressure solve reaches the test's water model.
TEST(SandBoiling, TheTestsWaterSolvesToTheScenariosTolerance) {
  const Scenario s = readScenario("demo", {"specimen.cache_dir=" + specimenCache(), "scenario.procedure=sand-boiling",
                                           "water.solver_tolerance=0.5", "water.solver_max_iterations=77",
                                           "time.end_time=0.001"});
  Simulation sim = openSimulation(s);
  // (Packed first where the specimen cache has none for this engine: packing.max_time ends it.)
  while (sim.control.phase == Phase::kPacking) advanceSimulation(sim, 500);
  advanceSimulation(sim, 5);
  ASSERT_NE(sim.control.phase, Phase::kPacking);
  EXPECT_EQ(sim.model.fluid.solver_tolerance, 0.5);
  EXPECT_EQ(sim.model.fluid.solver_max_iterations, 77);
  EXPECT_LE(sim.ws.fluid.last_iterations, 77);
}

TEST(SandBoiling, InjectionLiftsTheGrainsAboveIt) {
  const Scenario s = readScenario("demo", {"specimen.cache_dir=" + specimenCache(), "scenario.procedure=sand-boiling",
                                           "boiling.injection_cell=[2,2,2]", "boiling.kz_factor=10",
                                           "boiling.injection_start=0.005", "boiling.injection_end=1",
                                           "boiling.injection_rate=4e-7", "time.end_time=0.06",
                                           "output.probes=[[2,2,2],[2,2,3],[2,2,4],[4,2,2]]"});
  Simulation sim = openSimulation(s);
  const core::CellGrid grid = sim.model.fluid.grid;
  const core::State start = sim.state;
  bool checked_flow = false;
  while (!simulationDone(sim)) {
    advanceSimulation(sim, 250);
    if (!checked_flow && sim.control.phase == Phase::kInjecting && sim.state.time > 0.01) {
      // Flow out of the injection cell (j,k,l) = (1,1,1) 0-based: up through its +z face,
      // sideways through its four side faces.
      const core::FluidState& f = sim.state.fluid;
      const int c = grid.index(1, 1, 1);
      const double up = f.face_flow[2][c];
      const double side = std::abs(f.face_flow[0][c]) + std::abs(f.face_flow[0][grid.index(0, 1, 1)]) +
                          std::abs(f.face_flow[1][c]) + std::abs(f.face_flow[1][grid.index(1, 0, 1)]);
      EXPECT_GT(up, 0.0);
      EXPECT_GT(up, side) << "up " << up << " m^3/s, sideways " << side << " m^3/s";
      checked_flow = true;
    }
  }
  EXPECT_TRUE(checked_flow);
  // Pressures during the injection: the injection cell above the cell over it and above a cell
  // at its level two columns away at every output; on average the column over it is
  // pressurised too (the water leaves through the drained top). Not cell by cell: the grains the
  // seepage lifts pump water as they go, by as much as the seepage drop, so in one packing the
  // cell just above averaged -8 Pa (of 226 Pa in the injection cell) while the one over it held
  // +45 Pa.
  int rows = 0;
  double u_above = 0.0, u_injection = 0.0, u_before = 0.0;
  for (const HistoryRow& r : sim.history.rows) {
    if (r.time < s.injection_start) u_before = std::max(u_before, std::abs(r.probe_u[0]));
    if (r.phase != static_cast<int>(Phase::kInjecting) || r.time < 0.01) continue;
    ++rows;
    EXPECT_GT(r.probe_u[0], r.probe_u[1]) << r.time;
    EXPECT_GT(r.probe_u[0], r.probe_u[3]) << r.time;
    EXPECT_GT(r.probe_u[0], 0.0);
    u_above += 0.5 * (r.probe_u[1] + r.probe_u[2]);
    u_injection += r.probe_u[0];
  }
  ASSERT_GT(rows, 10);
  u_above /= rows;
  u_injection /= rows;
  EXPECT_GT(u_above, 0.0);
  // Before the injection the water was at rest: the injection is what raised the pressure.
  EXPECT_LT(u_before, 0.2 * u_injection) << u_before << " Pa before, " << u_injection << " Pa during";
  // Elements that started in the column above the injection cell rise; the others less.
  double dz_above = 0.0, dz_other = 0.0;
  int n_above = 0, n_other = 0;
  for (std::size_t i = 0; i < start.size(); ++i) {
    const core::Vec3i c = grid.cellOf(start.x[i]);
    const double dz = sim.state.travel[i].z() - start.travel[i].z();
    if (c[0] == 1 && c[1] == 1 && c[2] >= 1) {
      dz_above += dz;
      ++n_above;
    } else if (c[0] == 3 || c[1] == 3) {
      dz_other += dz;
      ++n_other;
    }
  }
  ASSERT_GT(n_above, 0);
  ASSERT_GT(n_other, 0);
  dz_above /= n_above;
  dz_other /= n_other;
  EXPECT_GT(dz_above, 0.05 * s.radius_mean) << dz_above;
  EXPECT_GT(dz_above, dz_other + 0.05 * s.radius_mean) << dz_above << " vs " << dz_other;
}

}  // namespace
}  // namespace qs::app
