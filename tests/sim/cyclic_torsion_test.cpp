// Cyclic torsion (seed Fig. 8), reduced for the suite: the demo scenario's specimen (576
// elements, 4x4x4 cells, packed once and cached) instead of cyclic-torsion's 2 400 elements; the
// same procedure, water and loading code.
//
// Undrained (every face closed), the loose packing liquefies within a few of its 8 cycles and
// must then hold for the cycles after, as a laboratory specimen does:
//  - r_u reaches 0.9, and stays within [0.9, 1.1] from then on (r_u = 1 when the water carries
//    the whole applied vertical stress);
//  - the base shear stress amplitude of the last cycle is below 30 % of the first cycle's;
//  - the kinetic energy over the last cycle stays below 10 times its median over the loading
//    (the liquefied specimen once blew up: its kinetic energy grew e-fold every 1.5 ms);
//  - sigma'_v + u_mean stays within 3 % of the applied vertical stress (total stress shared:
//    sigma = sigma' + u; the specimen's own weight adds about 0.5 % at the stress region's
//    mid-height);
//  - the void ratio stays within 1e-3 of its value when loading began (undrained: the volume
//    changes by u/E_w ~ 1e-5 only), and the water balance closes to round-off;
//  - no element leaves the specimen: none beyond a grain diameter outside the y sides, none
//    through the loading plate.
// Drained at the top, the same specimen and loading: the water the contracting skeleton squeezes
// out leaves, so r_u stays below 0.2, the specimen densifies, and the base shear stress keeps
// its amplitude.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/simulation.h"
#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

struct Loading {
  std::vector<const HistoryRow*> rows;  // loading rows (and the final one)
  std::vector<double> shear_amplitude;  // per cycle, Pa
  double t0 = 0.0;                      // when the loading began, s
};

Loading loadingRows(const Simulation& sim) {
  Loading l;
  for (const HistoryRow& r : sim.history.rows) {
    if (r.phase == static_cast<int>(Phase::kLoading) || r.phase == static_cast<int>(Phase::kDone)) {
      l.rows.push_back(&r);
    }
  }
  if (l.rows.empty()) return l;
  const Scenario& s = sim.scenario;
  l.t0 = s.consolidation_time;  // the loading begins there
  l.shear_amplitude.assign(s.cycles, 0.0);
  for (const HistoryRow* r : l.rows) {
    const int cycle = std::min(s.cycles - 1, static_cast<int>((r->time - l.t0) / s.period));
    l.shear_amplitude[cycle] = std::max(l.shear_amplitude[cycle], std::abs(r->shear_stress_base));
  }
  return l;
}

Simulation runDemo(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"specimen.cache_dir=" + specimenCache()};
  all.insert(all.end(), sets.begin(), sets.end());
  Simulation sim = openSimulation(readScenario("demo", all));
  while (!simulationDone(sim)) {
    advanceSimulation(sim, 1000);
    cachePackedSpecimen(sim);  // packed once for the tests after
  }
  return sim;
}

TEST(CyclicTorsion, UndrainedLoadingLiquefiesTheLoosePackingWhichThenHolds) {
  const Simulation sim = runDemo({});
  const Scenario& s = sim.scenario;
  const Loading l = loadingRows(sim);
  ASSERT_GT(l.rows.size(), 300u);
  EXPECT_NEAR(l.rows.back()->time - l.t0, s.cycles * s.period, 1e-9);  // every cycle ran
  const double e0 = sim.control.void_ratio0;
  // The plate's load reached the skeleton.
  ASSERT_GT(sim.control.sigma_v0_measured, 0.5 * s.vertical_stress);

  double n_liquefied = -1.0, r_u_min_after = 1e9, r_u_max_after = -1e9;
  double e_dev = 0.0, total_dev = 0.0, balance = 0.0;
  std::vector<double> ke;
  double ke_last = 0.0;
  for (const HistoryRow* r : l.rows) {
    const double n = (r->time - l.t0) / s.period;
    if (n_liquefied < 0.0 && r->r_u >= 0.9) n_liquefied = n;
    if (n_liquefied >= 0.0) {
      r_u_min_after = std::min(r_u_min_after, r->r_u);
      r_u_max_after = std::max(r_u_max_after, r->r_u);
    }
    e_dev = std::max(e_dev, std::abs(r->void_ratio - e0));
    const double total = r->sigma_v_eff + r->u_mean;
    total_dev = std::max(total_dev, std::abs(total - s.vertical_stress) / s.vertical_stress);
    balance = std::max(balance, std::abs(r->water_balance_error));
    ke.push_back(r->kinetic_energy);
    if (n >= s.cycles - 1) ke_last = std::max(ke_last, r->kinetic_energy);
  }
  std::nth_element(ke.begin(), ke.begin() + ke.size() / 2, ke.end());
  const double ke_median = ke[ke.size() / 2];
  RecordProperty("cycles_to_liquefaction", std::to_string(n_liquefied));
  ASSERT_GE(n_liquefied, 0.0) << "never liquefied";
  EXPECT_LE(n_liquefied, s.cycles - 2) << "liquefied too late to show the cycles after";
  EXPECT_GE(r_u_min_after, 0.9);
  EXPECT_LE(r_u_max_after, 1.1);
  EXPECT_LT(l.shear_amplitude.back(), 0.3 * l.shear_amplitude.front())
      << "first cycle " << l.shear_amplitude.front() << " Pa, last " << l.shear_amplitude.back() << " Pa";
  EXPECT_GT(l.shear_amplitude.front(), 0.0);
  EXPECT_LT(ke_last, 10.0 * ke_median) << "median " << ke_median << " J";
  EXPECT_LT(total_dev, 0.03);
  EXPECT_LT(e_dev, 1e-3);
  EXPECT_LT(balance, 1e-12 * l.rows.back()->water_volume);

  // No element has left: the side elements bulge by a fraction of a grain, nothing crosses the
  // raft.
  const core::State& st = sim.state;
  const double ly = 2.0 * s.lattice[1] * s.spacing, d = 2.0 * s.radius_mean;
  double plate_top = -1e9;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st.type[i] == core::ElementType::kLoadingPlate) {
      plate_top = std::max(plate_top, st.x[i].z());
    }
  }
  for (std::size_t i = 0; i < st.size(); ++i) {
    EXPECT_GT(st.x[i].y(), -d) << "element " << i;
    EXPECT_LT(st.x[i].y(), ly + d) << "element " << i;
    if (st.type[i] != core::ElementType::kLoadingPlate) {
      EXPECT_LT(st.x[i].z(), plate_top) << "element " << i;
    }
  }
}

TEST(CyclicTorsion, DrainedTopKeepsThePorePressureLowAndDensifies) {
  const Simulation sim = runDemo({"faces.test.top=drained"});
  const Loading l = loadingRows(sim);
  ASSERT_GT(l.rows.size(), 300u);
  double r_u_max = 0.0;
  for (const HistoryRow* r : l.rows) r_u_max = std::max(r_u_max, r->r_u);
  const HistoryRow& last = *l.rows.back();
  const double e0 = sim.control.void_ratio0;
  EXPECT_LT(r_u_max, 0.2);
  // Densifies: by more than a hundred times the undrained test's volume change.
  EXPECT_LT(last.void_ratio, e0 - 1e-4) << "e0 = " << e0;
  EXPECT_GT(last.settlement, l.rows.front()->settlement);
  EXPECT_LT(last.boundary_inflow, l.rows.front()->boundary_inflow);  // water left through the top
  EXPECT_LT(std::abs(last.water_balance_error), 1e-12 * last.water_volume);
  // Keeps its strength: no collapse of the base shear stress.
  EXPECT_GT(l.shear_amplitude.back(), 0.7 * l.shear_amplitude.front())
      << "first cycle " << l.shear_amplitude.front() << " Pa, last " << l.shear_amplitude.back() << " Pa";
}

}  // namespace
}  // namespace qs::app
