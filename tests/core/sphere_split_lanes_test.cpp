// The SIMD batch of sphere splits gives the same bits as the scalar split, for every mask and for
// the awkward placements: planes through the centre, planes grazing the surface, corner points
// outside the sphere (no three-plane corner), negative offsets and negative zeros.
#include "core/sphere_split_lanes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "core/rng.h"
#include "core/sphere_box.h"

namespace qs::core {
namespace {

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Offsets for lane k of a batch: mostly random inside (-r, r), with special values mixed in.
double offset(Rng& rng, double r, int k, int a) {
  switch ((k * 3 + a) % 11) {
    case 0: return 0.0;
    case 1: return -0.0;
    case 2: return r * (1.0 - 1e-15);
    case 3: return -r * 0.999999;
    case 4: return 0.70710678 * r;  // pairs of these put the corner point near the surface
    default: return uniform(rng, -r, r);
  }
}

TEST(SphereSplitLanes, SameBitsAsTheScalarSplitForEveryMask) {
  Rng rng(7);
  int checked = 0;
  for (int mask = 0; mask < 8; ++mask) {
    for (int round = 0; round < 40; ++round) {
      SplitBatch b;
      const int count = 1 + round % SplitBatch::kCapacity;
      std::vector<Vec3> p(count);
      for (int k = 0; k < count; ++k) {
        b.r[k] = uniform(rng, 0.5e-3, 1.5e-3);
        for (int a = 0; a < 3; ++a) p[k][a] = offset(rng, b.r[k], k + round, a);
        b.px[k] = p[k][0], b.py[k] = p[k][1], b.pz[k] = p[k][2];
      }
      sphereSplitLanes(mask, count, b);
      for (int k = 0; k < count; ++k) {
        std::array<double, 8> volume;
        std::array<std::array<double, 4>, 3> area;
        sphereSplitPieces(b.r[k], p[k], mask, volume, area);
        for (int m = 0; m < 8; ++m) {
          ASSERT_TRUE(sameBits(b.volume[m][k], volume[m]))
              << "mask " << mask << " lane " << k << " volume[" << m << "] " << b.volume[m][k]
              << " vs " << volume[m];
        }
        for (int a = 0; a < 3; ++a) {
          for (int j = 0; j < 4; ++j) {
            ASSERT_TRUE(sameBits(b.area[a][j][k], area[a][j]))
                << "mask " << mask << " lane " << k << " area[" << a << "][" << j << "] "
                << b.area[a][j][k] << " vs " << area[a][j];
          }
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 4000);
}

}  // namespace
}  // namespace qs::core
