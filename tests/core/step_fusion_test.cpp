// step() folds passes over the elements into others (integrate.h): the drift packs what the
// pair pass reads and checks the skin, and the last force stage adds gravity and the second
// half kick element by element. With water it also runs the pore-pressure stage on one thread
// while the others start the contacts. These must be pure reorganisations: the same bits as
// stepByStage (step.h), each stage its own pass, for the DEM alone and with the pore water.
#include "core/step.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/boundary.h"
#include "core/contact_force.h"
#include "core/integrate.h"
#include "core/measure.h"
#include "core/neighbour.h"
#include "core/pore_water.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

// Water over the pour: cells two diameters wide, real water stiffness, drained top.
void addWater(test::Scene& s) {
  double z_top = 0.0;
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    z_top = std::max(z_top, s.state.x[i].z() + s.state.radius[i]);
  }
  FluidModel& f = s.model.fluid;
  f.enabled = true;
  f.grid = coveringGrid(s.model.domain, 3.6e-3, z_top + 3.6e-3);
  f.bulk_modulus = 2.2e9;
  f.permeability = Vec3::Constant(1.0e-4);
  f.scheme = FluidModel::Scheme::kImplicit;
  f.faces[5].condition = FaceCondition::kDrained;
  initFluid(s.model, s.state, s.ws);
}

void expectSameBits(bool water, int n_threads) {
  test::Scene fused = test::pour(10, 6, 6, 7, n_threads);
  if (water) addWater(fused);
  test::Scene staged = fused;
  ASSERT_TRUE(canFinishElementwise(fused.model));
  const std::int64_t rebuilds = fused.ws.n_rebuilds;
  for (int k = 0; k < 400; ++k) {
    step(fused.model, fused.state, fused.ws);
    stepByStage(staged.model, Inputs{}, staged.state, staged.ws);
    if (k % 50 == 49) {
      ASSERT_EQ(stateHash(fused.state), stateHash(staged.state)) << "after step " << k + 1;
    }
  }
  EXPECT_EQ(fused.state.x, staged.state.x);
  EXPECT_EQ(fused.state.v, staged.state.v);
  EXPECT_EQ(fused.state.force, staged.state.force);
  EXPECT_EQ(fused.state.fluid.pressure, staged.state.fluid.pressure);
  EXPECT_EQ(fused.state.step, staged.state.step);
  // The pour moves: the folded skin check must have asked for rebuilds, as needsRebuild did.
  EXPECT_GT(fused.ws.n_rebuilds, rebuilds);
  EXPECT_EQ(fused.ws.n_rebuilds, staged.ws.n_rebuilds);
}

TEST(Step, FoldedPassesGiveTheBitsOfTheStageByStageStepForTheDem) {
  expectSameBits(false, 1);
  expectSameBits(false, 2);
}

TEST(Step, FoldedPassesGiveTheBitsOfTheStageByStageStepWithWater) {
  expectSameBits(true, 1);
  expectSameBits(true, 2);
}

}  // namespace
}  // namespace qs::core
