// Neighbour search: the Verlet list with its half-skin rebuild rule never misses a contact, and
// which superset of candidate pairs the list holds never changes a result (state.h).
#include "core/neighbour.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "core/measure.h"
#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

TEST(Neighbours, VerletListGivesTheSameBitsAsRebuildingEveryStep) {
  // The same pour twice: once with the half-skin rule, once with the list rebuilt before every
  // step. A pair missed by a stale list, or a spring lost across a rebuild, changes the bits.
  test::Scene lazy = test::pour(10, 6, 6, 99, 1);
  test::Scene eager = lazy;
  constexpr int kSteps = 600;
  for (int k = 0; k < kSteps; ++k) {
    step(lazy.model, lazy.state, lazy.ws);
    eager.state.contacts.x_ref.clear();
    step(eager.model, eager.state, eager.ws);
  }
  EXPECT_LT(lazy.ws.n_rebuilds, eager.ws.n_rebuilds / 4) << "the skin should save rebuilds";
  EXPECT_GT(lazy.ws.n_rebuilds, 1) << "the pour should move far enough to need rebuilds";
  EXPECT_GT(touchingPairs(lazy.ws), 0u);
  EXPECT_EQ(stateHash(lazy.state), stateHash(eager.state));
  EXPECT_EQ(lazy.state.x, eager.state.x);
}

TEST(Neighbours, RebuildAfterHalfTheSkin) {
  test::Scene s;
  s.model.domain.hi = Vec3::Constant(0.02);
  s.model.gravity = Vec3::Zero();
  s.model.n_threads = 1;
  addParticle(s.state, Vec3(0.01, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
  addParticle(s.state, Vec3(0.005, 0.005, 0.005), 1.0e-3, test::kQuartzDensity);
  prepareState(s.state, 0);
  EXPECT_TRUE(needsRebuild(s.model, s.state)) << "a fresh state has no list";
  rebuildNeighbours(s.model, s.state, s.ws);
  EXPECT_FALSE(needsRebuild(s.model, s.state));
  s.state.x[1].x() += 0.49 * s.model.skin;
  EXPECT_FALSE(needsRebuild(s.model, s.state));
  s.state.x[1].x() += 0.02 * s.model.skin;
  EXPECT_TRUE(needsRebuild(s.model, s.state));
}

TEST(Neighbours, RefusesAPeriodicAxisShorterThanTwoCutOffs) {
  test::Scene s;
  s.model.domain.hi = Vec3(4.0e-3, 0.02, 0.02);  // cut-off 2.4 mm: needs 4.8 mm
  s.model.domain.periodic = {true, false, false};
  addParticle(s.state, Vec3(0.002, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
  prepareState(s.state, 0);
  EXPECT_THROW(rebuildNeighbours(s.model, s.state, s.ws), std::invalid_argument);
}

}  // namespace
}  // namespace qs::core
