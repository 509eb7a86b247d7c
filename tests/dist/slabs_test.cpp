// The slabs' geometry: who owns a coordinate, and who holds a copy of it.
#include "dist/slabs.h"

#include <gtest/gtest.h>

#include "core/particles.h"

namespace qs::dist {
namespace {

Slabs threeSlabs(bool periodic) {
  Slabs s;
  s.axis = 0;
  s.periodic = periodic;
  s.lo = 0.0, s.hi = 3.0;
  s.cut = {0.0, 1.0, 2.0, 3.0};
  return s;
}

TEST(Slabs, OwnerIsTheSlabHoldingTheCoordinate) {
  const Slabs s = threeSlabs(false);
  EXPECT_EQ(s.owner(0.0), 0);
  EXPECT_EQ(s.owner(0.999), 0);
  EXPECT_EQ(s.owner(1.0), 1);  // a plane belongs to the slab above it
  EXPECT_EQ(s.owner(2.5), 2);
  // A bounded axis: the end slabs reach out to infinity.
  EXPECT_EQ(s.owner(-5.0), 0);
  EXPECT_EQ(s.owner(7.0), 2);
}

TEST(Slabs, HaloReachesAcrossCutsAndThePeriodicSeam) {
  const Slabs bounded = threeSlabs(false), periodic = threeSlabs(true);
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

TEST(Slabs, CutAtEqualCountsOnCellFaces) {
  core::Model model;
  model.domain.lo = core::Vec3::Zero();
  model.domain.hi = core::Vec3(0.04, 0.01, 0.01);
  model.domain.periodic = {true, false, false};
  core::State state;
  for (int i = 0; i < 400; ++i) {
    // Denser towards x = 0: equal counts put the cuts closer together there.
    const double t = (i + 0.5) / 400.0;
    core::addParticle(state, core::Vec3(0.04 * t * t, 0.005, 0.005), 1e-4, 2650.0);
  }
  Slabs s = cutSlabs(model, state, 4);
  ASSERT_EQ(s.ranks(), 4);
  EXPECT_EQ(s.axis, 0);
  for (int r = 0; r < 4; ++r) {
    int owned = 0;
    for (const core::Vec3& x : state.x) owned += s.owner(x[0]) == r ? 1 : 0;
    EXPECT_EQ(owned, 100) << "slab " << r;
  }
  // With water, every cut on a face of the 2 mm cells.
  model.fluid.enabled = true;
  model.fluid.grid.origin = core::Vec3::Zero();
  model.fluid.grid.width = core::Vec3::Constant(0.002);
  model.fluid.grid.n = core::Vec3i(20, 5, 5);
  s = cutSlabs(model, state, 4);
  for (int k = 0; k <= 4; ++k) {
    const double faces = s.cut[k] / 0.002;
    EXPECT_NEAR(faces, std::round(faces), 1e-9) << "cut " << k << " at " << s.cut[k];
  }
}

}  // namespace
}  // namespace qs::dist
