// The bricks' geometry: who owns a position, and who holds a copy of it.
#include "dist/bricks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/particles.h"

namespace qs::dist {
namespace {

AxisCuts threeParts(bool periodic) {
  AxisCuts s;
  s.periodic = periodic;
  s.lo = 0.0, s.hi = 3.0;
  s.cut = {0.0, 1.0, 2.0, 3.0};
  return s;
}

TEST(Bricks, OwnerIsThePartHoldingTheCoordinate) {
  const AxisCuts s = threeParts(false);
  EXPECT_EQ(s.owner(0.0), 0);
  EXPECT_EQ(s.owner(0.999), 0);
  EXPECT_EQ(s.owner(1.0), 1);  // a plane belongs to the slab above it
  EXPECT_EQ(s.owner(2.5), 2);
  // A bounded axis: the end slabs reach out to infinity.
  EXPECT_EQ(s.owner(-5.0), 0);
  EXPECT_EQ(s.owner(7.0), 2);
}

TEST(Bricks, HaloReachesAcrossCutsAndThePeriodicSeam) {
  const AxisCuts bounded = threeParts(false), periodic = threeParts(true);
  // 0.1 above the first cut: slab 0 holds it within a halo of 0.2, not of 0.05.
  EXPECT_TRUE(bounded.within(1.1, 0, 0.2));
  EXPECT_FALSE(bounded.within(1.1, 0, 0.05));
  EXPECT_FALSE(bounded.within(1.1, 2, 0.2));
  // Near the top of the last slab: only across the seam does slab 0 hold it.
  EXPECT_FALSE(bounded.within(2.95, 0, 0.2));
  EXPECT_TRUE(periodic.within(2.95, 0, 0.2));
  EXPECT_TRUE(periodic.within(0.05, 2, 0.2));
  EXPECT_FALSE(periodic.within(0.5, 2, 0.2));
}

TEST(Bricks, CornerIsHeldByTheFourBricksAroundIt) {
  Bricks b;
  b.axis[0] = threeParts(true);
  b.axis[1] = threeParts(false);
  ASSERT_EQ(b.ranks(), 9);
  // Near the corner of bricks (0,0), (1,0), (0,1), (1,1): all four hold it, no other does.
  const core::Vec3 x(1.05, 0.97, 0.5);
  EXPECT_EQ(b.owner(x), b.rankOf(1, 0, 0));
  std::vector<int> holders;
  b.forEachHolder(x, 0.1, [&](int r) { holders.push_back(r); });
  std::sort(holders.begin(), holders.end());
  EXPECT_EQ(holders, (std::vector<int>{0, 1, 3, 4}));
  for (int r = 0; r < 9; ++r) {
    EXPECT_EQ(b.within(x, r, 0.1), std::count(holders.begin(), holders.end(), r) == 1) << r;
  }
  // Across the periodic seam of x: the bricks at x = 0 hold what lies just below x = 3.
  holders.clear();
  b.forEachHolder(core::Vec3(2.95, 1.5, 0.0), 0.1, [&](int r) { holders.push_back(r); });
  std::sort(holders.begin(), holders.end());
  EXPECT_EQ(holders, (std::vector<int>{3, 5}));
}

// A box 40 x 10 x 10 mm, periodic along x, and 400 grains along it, denser towards x = 0
// (equal counts put the cuts closer together there).
core::Model longBox() {
  core::Model model;
  model.domain.lo = core::Vec3::Zero();
  model.domain.hi = core::Vec3(0.04, 0.01, 0.01);
  model.domain.periodic = {true, false, false};
  return model;
}
core::State denserTowardsZero() {
  core::State state;
  for (int i = 0; i < 400; ++i) {
    const double t = (i + 0.5) / 400.0;
    core::addParticle(state, core::Vec3(0.04 * t * t, 0.005, 0.005), 1e-4, 2650.0);
  }
  return state;
}

TEST(Bricks, CutAtEqualCountsOnCellFaces) {
  core::Model model = longBox();
  const core::State state = denserTowardsZero();
  Bricks b = cutBricks(model, state, 4);
  ASSERT_EQ(b.ranks(), 4);
  EXPECT_EQ(b.shape(), "4 x 1 x 1");  // slabs across the longest axis, each thick enough
  for (int r = 0; r < 4; ++r) {
    int owned = 0;
    for (const core::Vec3& x : state.x) owned += b.owner(x) == r ? 1 : 0;
    EXPECT_EQ(owned, 100) << "slab " << r;
  }
  // With water, every cut on a face of the 2 mm cells.
  model.fluid.enabled = true;
  model.fluid.grid.origin = core::Vec3::Zero();
  model.fluid.grid.width = core::Vec3::Constant(0.002);
  model.fluid.grid.n = core::Vec3i(20, 5, 5);
  b = cutBricks(model, state, 4);
  for (int k = 0; k <= 4; ++k) {
    const double faces = b.axis[0].cut[k] / 0.002;
    EXPECT_NEAR(faces, std::round(faces), 1e-9) << "cut " << k << " at " << b.axis[0].cut[k];
  }
}

TEST(Bricks, CutBySpeedGivesEachRankItsShare) {
  // Ranks of speeds 1 : 2 : 3 : 2 (elements a second) own 1/8, 2/8, 3/8 and 2/8 of the 400
  // elements: each part's count at the elements' quantile of the speeds summed below it.
  const core::Model model = longBox();
  const core::State state = denserTowardsZero();
  const Bricks b = cutBricks(model, state, 4, {1.0, 2.0, 3.0, 2.0});
  ASSERT_EQ(b.shape(), "4 x 1 x 1");
  const int expected[4] = {50, 100, 150, 100};
  for (int r = 0; r < 4; ++r) {
    int owned = 0;
    for (const core::Vec3& x : state.x) owned += b.owner(x) == r ? 1 : 0;
    EXPECT_EQ(owned, expected[r]) << "slab " << r;
  }
  // Equal speeds cut as no speeds do.
  const Bricks even = cutBricks(model, state, 4, {5.0, 5.0, 5.0, 5.0});
  EXPECT_EQ(even.axis[0].cut, cutBricks(model, state, 4).axis[0].cut);
}

TEST(Bricks, TooThinForSlabsCutsAGrid) {
  // A square specimen 20 halos wide: 16 slabs would be thinner than two halos, 4 x 4 bricks are not.
  core::Model model;
  model.domain.lo = core::Vec3::Zero();
  model.domain.hi = core::Vec3(0.02, 0.02, 0.01);
  model.domain.periodic = {true, true, false};
  model.skin = 1e-4;
  core::State state;
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 20; ++j) {
      core::addParticle(state, core::Vec3((i + 0.5) * 1e-3, (j + 0.5) * 1e-3, 0.005), 4e-4, 2650.0);
    }
  }
  const double h = haloWidth(model, state);
  EXPECT_NEAR(h, 1e-3, 1e-12);
  const Bricks b = cutBricks(model, state, 16);
  EXPECT_EQ(b.shape(), "4 x 4 x 1");
  // 4 ranks: slabs (across x or y, the same area) are thick enough.
  const std::string four = cutBricks(model, state, 4).shape();
  EXPECT_TRUE(four == "4 x 1 x 1" || four == "1 x 4 x 1") << four;
}

}  // namespace
}  // namespace qs::dist
