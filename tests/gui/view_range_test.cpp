// The window and the headless frames colour a quantity alike: the same map and the same range
// (fixed where the quantity has a physical one in the scenario, from the data where not), both
// from the quantity table.
#include <gtest/gtest.h>

#include "app/gui/view.h"
#include "app/headless/run_frames.h"
#include "app/io/scenario_file.h"

namespace qs::app {
namespace {

TEST(ViewRange, TheWindowAndTheFramesShareMapAndRange) {
  int fixed = 0;
  for (const char* name : {"cyclic-torsion", "sand-boiling", "consolidation"}) {
    const Scenario s = readScenario(name, {});
    for (const QuantityInfo& q : quantities()) {
      SCOPED_TRACE(std::string(name) + ", " + q.name);
      ViewSettings v;
      chooseQuantity(v, q.quantity, s);
      const FramePlan p = planFrames(s, "/tmp/unused", "320x180", q.name, "iso", "", 25.0, 0.0, 0.0, false, false);
      EXPECT_EQ(v.color_by, q.quantity);
      EXPECT_EQ(v.map, p.options.scene.map);
      EXPECT_EQ(v.auto_range, p.options.scene.auto_range);
      if (!v.auto_range) {
        ++fixed;
        EXPECT_FLOAT_EQ(v.range_lo, static_cast<float>(p.options.scene.lo));
        EXPECT_FLOAT_EQ(v.range_hi, static_cast<float>(p.options.scene.hi));
      }
    }
  }
  // The pressure, r_u (0..1) and the grains' effective stress in every scenario.
  EXPECT_EQ(fixed, 9);
  ViewSettings v;
  // The effective stress from nothing to what the skeleton carries before the test: sigma_v.
  chooseQuantity(v, Quantity::kEffectiveStress, readScenario("cyclic-torsion", {}));
  EXPECT_FALSE(v.auto_range);
  EXPECT_FLOAT_EQ(v.range_lo, 0.0f);
  EXPECT_FLOAT_EQ(v.range_hi, 20e3f);
  chooseQuantity(v, Quantity::kPressure, readScenario("cyclic-torsion", {}));
  EXPECT_FALSE(v.auto_range);
  EXPECT_FLOAT_EQ(v.range_hi, 20e3f);  // sigma_v
  EXPECT_FLOAT_EQ(v.range_lo, -20e3f);
  chooseQuantity(v, Quantity::kPressure, readScenario("consolidation", {}));
  EXPECT_FLOAT_EQ(v.range_hi, 20e3f);  // the step
  // Sand boiling: the grains' weight in water on the base, (rho_s - rho_w) g V_s / A, with V_s
  // the 2 400 grains of radius 1 mm (sd 0.15 mm) on a 27 mm square: about 238 Pa.
  const Scenario sb = readScenario("sand-boiling", {});
  chooseQuantity(v, Quantity::kPressure, sb);
  const double vs = 2400 * 4.0 / 3.0 * 3.14159265 * 1e-3 * (1e-6 + 3 * 0.15e-3 * 0.15e-3);
  EXPECT_NEAR(v.range_hi, 1650 * 9.81 * vs / (0.027 * 0.027), 1.0);
}

}  // namespace
}  // namespace qs::app
