// Undrained cyclic torsion liquefies (seed Fig. 8). Reduced for the suite: the demo scenario's
// specimen (576 elements, 4x4x4 cells, packed once and cached) instead of cyclic-torsion's 2 400
// elements; the same procedure, water and loading code. Checks:
//  - r_u reaches 0.9;
//  - the base shear stress amplitude of the last cycle is below 30 % of the first cycle's;
//  - the void ratio of the specimen cells stays within 1 % of its value when loading began;
//  - sigma'_v + u_mean stays within 10 % of its initial value (total stress shared, sigma = sigma' + u).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/simulation.h"
#include "tests/app/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

TEST(CyclicTorsion, UndrainedLoadingLiquefiesTheLoosePacking) {
  const Scenario s = readScenario("demo", {"specimen.cache_dir=" + specimenCache()});
  Simulation sim = makeSimulation(s);
  while (!simulationDone(sim)) advanceSimulation(sim, 1000);

  const auto& rows = sim.history.rows;
  std::vector<const HistoryRow*> load;
  for (const HistoryRow& r : rows) {
    if (r.phase == static_cast<int>(Phase::kLoading) || r.phase == static_cast<int>(Phase::kDone)) load.push_back(&r);
  }
  ASSERT_GT(load.size(), 50u);
  const double t0 = load.front()->time;
  const double sigma0 = sim.control.sigma_v0;
  const double e0 = sim.control.void_ratio0;
  ASSERT_GT(sigma0, 0.5 * s.vertical_stress);  // the plate's load reached the skeleton
  const double total0 = load.front()->sigma_v_eff + load.front()->u_mean;

  double r_u_max = 0.0, e_dev = 0.0, total_dev = 0.0;
  std::vector<double> amp(s.cycles, 0.0);
  for (const HistoryRow* r : load) {
    r_u_max = std::max(r_u_max, r->r_u);
    e_dev = std::max(e_dev, std::abs(r->void_ratio - e0) / e0);
    total_dev = std::max(total_dev, std::abs(r->sigma_v_eff + r->u_mean - total0) / total0);
    const int cycle = std::min(s.cycles - 1, static_cast<int>((r->time - t0) / s.period));
    amp[cycle] = std::max(amp[cycle], std::abs(r->shear_stress_base));
  }
  RecordProperty("r_u_max", std::to_string(r_u_max));
  EXPECT_GE(r_u_max, 0.9);
  EXPECT_LT(amp.back(), 0.3 * amp.front()) << "first cycle " << amp.front() << " Pa, last " << amp.back() << " Pa";
  EXPECT_GT(amp.front(), 0.0);
  EXPECT_LT(e_dev, 0.01);
  EXPECT_LT(total_dev, 0.10);
}

}  // namespace
}  // namespace qs::app
