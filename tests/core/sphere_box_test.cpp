// Exact sphere-box volumes against closed forms, Monte Carlo and partitions of the sphere.
#include "core/sphere_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

#include "core/rng.h"

namespace qs::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRel = 1.0e-12;  // closed forms and partitions: round-off only
constexpr double kBig = 1.0e3;    // a box face this far away does not cut the sphere

double sphereVolume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

TEST(SphereBox, SphereInsideIsWholeVolume) {
  const double r = 1.3e-3;
  const Vec3 c(0.2, -0.1, 0.05);
  const double v = sphereBoxVolume(c, r, c - Vec3::Constant(1.5 * r), c + Vec3(r, 2 * r, 3 * r));
  EXPECT_NEAR(v, sphereVolume(r), kRel * sphereVolume(r));
}

TEST(SphereBox, BoxMissingTheSphereIsEmpty) {
  const double r = 1.0;
  EXPECT_EQ(sphereBoxVolume(Vec3::Zero(), r, Vec3(1.0, -1, -1), Vec3(2, 1, 1)), 0.0);
  // The box corner region beyond the sphere although every slab overlaps it.
  EXPECT_EQ(sphereBoxVolume(Vec3::Zero(), r, Vec3(0.75, 0.75, -1), Vec3(2, 2, 1)), 0.0);
}

TEST(SphereBox, OnePlaneGivesSphericalCap) {
  const double r = 2.0e-3;
  const Vec3 c(1.0, 2.0, 3.0);
  for (double a : {-0.95, -0.6, -0.2, 0.0, 0.1, 0.5, 0.9, 0.99}) {
    const double h = r - a * r;  // cap height above the plane x = c.x + a r
    const double cap = kPi * h * h * (3.0 * r - h) / 3.0;
    for (int axis = 0; axis < 3; ++axis) {
      Vec3 lo = c - Vec3::Constant(kBig);
      const Vec3 hi = c + Vec3::Constant(kBig);
      lo[axis] = c[axis] + a * r;
      EXPECT_NEAR(sphereBoxVolume(c, r, lo, hi), cap, kRel * sphereVolume(r)) << a << " " << axis;
    }
    EXPECT_NEAR(sphereCapVolume(r, a * r), cap, kRel * cap);
    EXPECT_NEAR(4.0 * sphereCornerVolume(r, std::max(a, 0.0) * r, 0, 0),
                a >= 0 ? cap : 0.5 * sphereVolume(r), kRel * sphereVolume(r));
  }
}

TEST(SphereBox, PlanesThroughTheCentreGiveHalfQuarterEighth) {
  const double r = 0.7;
  const double v = sphereVolume(r);
  const Vec3 c = Vec3::Zero();
  const Vec3 hi = Vec3::Constant(kBig);
  EXPECT_NEAR(sphereBoxVolume(c, r, Vec3(0, -kBig, -kBig), hi), v / 2, kRel * v);
  EXPECT_NEAR(sphereBoxVolume(c, r, Vec3(-kBig, 0, -kBig), hi), v / 2, kRel * v);
  EXPECT_NEAR(sphereBoxVolume(c, r, Vec3(0, 0, -kBig), hi), v / 4, kRel * v);
  EXPECT_NEAR(sphereBoxVolume(c, r, Vec3(-kBig, 0, 0), hi), v / 4, kRel * v);
  EXPECT_NEAR(sphereBoxVolume(c, r, Vec3(0, 0, 0), hi), v / 8, kRel * v);
  EXPECT_NEAR(sphereBoxVolume(c, r, -hi, Vec3(0, 0, 0)), v / 8, kRel * v);
  EXPECT_NEAR(sphereCornerVolume(r, 0, 0, 0), v / 8, kRel * v);
}

TEST(SphereBox, CornerVolumeIsSymmetricInItsArguments) {
  const double r = 1.0;
  Rng rng(7);
  for (int t = 0; t < 200; ++t) {
    const double a = uniform(rng, 0.0, 0.7), b = uniform(rng, 0.0, 0.7), c = uniform(rng, 0.0, 0.7);
    const double f = sphereCornerVolume(r, a, b, c);
    EXPECT_NEAR(sphereCornerVolume(r, b, c, a), f, kRel * sphereVolume(r));
    EXPECT_NEAR(sphereCornerVolume(r, c, a, b), f, kRel * sphereVolume(r));
    EXPECT_NEAR(sphereCornerVolume(r, b, a, c), f, kRel * sphereVolume(r));
  }
}

// Random boxes against random points: the estimate's standard error is
// V_cube sqrt(p (1 - p) / N); 5 standard errors (plus round-off) bound a correct formula.
TEST(SphereBox, MatchesMonteCarloOnRandomPlacements) {
  Rng rng(12345);
  const int n_samples = 200000;
  for (int t = 0; t < 12; ++t) {
    const double r = uniform(rng, 0.5, 2.0);
    const Vec3 c(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
    Vec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      const double u = uniform(rng, -1.2 * r, 1.2 * r), w = uniform(rng, -1.2 * r, 1.2 * r);
      lo[a] = c[a] + std::min(u, w);
      hi[a] = c[a] + std::max(u, w) + 0.1 * r;
    }
    const double exact = sphereBoxVolume(c, r, lo, hi);
    // Sample the box itself (clipped to the sphere's bounding cube).
    Vec3 slo = lo.cwiseMax(c - Vec3::Constant(r)), shi = hi.cwiseMin(c + Vec3::Constant(r));
    const double vbox = (shi - slo).prod();
    int inside = 0;
    for (int s = 0; s < n_samples; ++s) {
      const Vec3 p(uniform(rng, slo.x(), shi.x()), uniform(rng, slo.y(), shi.y()),
                   uniform(rng, slo.z(), shi.z()));
      if ((p - c).squaredNorm() <= r * r) ++inside;
    }
    const double frac = static_cast<double>(inside) / n_samples;
    const double estimate = vbox * frac;
    const double se = vbox * std::sqrt(std::max(frac * (1 - frac), 1.0 / n_samples) / n_samples);
    EXPECT_NEAR(exact, estimate, 5.0 * se + 1e-12 * vbox) << "placement " << t;
  }
}

// Any grid covering the sphere partitions it: the pieces sum to the whole.
TEST(SphereBox, PiecesOverAnyCoveringGridSumToTheSphere) {
  Rng rng(99);
  for (int t = 0; t < 40; ++t) {
    const double r = uniform(rng, 0.3, 3.0);
    const Vec3 c(uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2));
    const Vec3 width(uniform(rng, 0.3 * r, 2.5 * r), uniform(rng, 0.3 * r, 2.5 * r),
                     uniform(rng, 0.3 * r, 2.5 * r));
    const Vec3 origin = c - Vec3::Constant(r) - width.cwiseProduct(Vec3(uniform01(rng), uniform01(rng), uniform01(rng)));
    double sum = 0.0;
    for (int i = 0; origin.x() + i * width.x() < c.x() + r; ++i) {
      for (int j = 0; origin.y() + j * width.y() < c.y() + r; ++j) {
        for (int k = 0; origin.z() + k * width.z() < c.z() + r; ++k) {
          const Vec3 lo = origin + Vec3(i, j, k).cwiseProduct(width);
          sum += sphereBoxVolume(c, r, lo, lo + width);
        }
      }
    }
    EXPECT_NEAR(sum, sphereVolume(r), kRel * sphereVolume(r)) << "grid " << t;
  }
}

// The split pieces used by the pore-volume stage agree with the box volumes of the eight octant
// boxes and sum to the sphere.
// The box of piece m of a sphere at the origin split by the planes p (on the axes in split):
// false when m has a + side on an axis that is not split (no such piece).
bool pieceBox(const Vec3& p, const std::array<bool, 3>& split, int m, Vec3& lo, Vec3& hi) {
  for (int a = 0; a < 3; ++a) {
    const bool plus = ((m >> a) & 1) != 0;
    if (!split[a]) {
      if (plus) return false;
      lo[a] = -kBig;
      hi[a] = kBig;
    } else {
      lo[a] = plus ? p[a] : -kBig;
      hi[a] = plus ? kBig : p[a];
    }
  }
  return true;
}

TEST(SphereBox, SplitPiecesMatchBoxVolumes) {
  Rng rng(5);
  const double r = 1.0;
  const double v = sphereVolume(r);
  for (int t = 0; t < 300; ++t) {
    const Vec3 p(uniform(rng, -r, r), uniform(rng, -r, r), uniform(rng, -r, r));
    const std::array<bool, 3> split = {(t & 1) != 0, (t & 2) != 0, (t & 4) != 0};
    const auto piece = sphereSplitVolumes(r, p, split);
    double sum = 0.0;
    for (int m = 0; m < 8; ++m) {
      Vec3 lo, hi;
      if (!pieceBox(p, split, m, lo, hi)) {
        EXPECT_EQ(piece[m], 0.0);
        continue;
      }
      EXPECT_NEAR(piece[m], sphereBoxVolume(Vec3::Zero(), r, lo, hi), kRel * v) << t << " " << m;
      sum += piece[m];
    }
    EXPECT_NEAR(sum, v, kRel * v);
  }
}

// The cut-face areas are the rates at which the split volumes move across the planes:
// d(piece on the + side)/d(plane offset) = -(its cross-section in that plane); checked by central
// differences, and the disc pieces sum to the whole cross-section.
TEST(SphereBox, DiscSplitAreasAreTheDerivativesOfTheSplitVolumes) {
  Rng rng(17);
  const double r = 1.0, eps = 1e-6;
  for (int t = 0; t < 100; ++t) {
    const Vec3 p(uniform(rng, -0.9, 0.9), uniform(rng, -0.9, 0.9), uniform(rng, -0.9, 0.9));
    const std::array<bool, 3> split = {true, (t & 1) != 0, (t & 2) != 0};
    const double rho = std::sqrt(r * r - p.x() * p.x());
    const auto area = discSplitAreas(rho, {p.y(), p.z()}, {split[1], split[2]});
    EXPECT_NEAR(area[0] + area[1] + area[2] + area[3], kPi * rho * rho, kRel * kPi);
    Vec3 up = p, down = p;
    up.x() += eps;
    down.x() -= eps;
    const auto vu = sphereSplitVolumes(r, up, split), vd = sphereSplitVolumes(r, down, split);
    for (int k = 0; k < 4; ++k) {
      const int m = 1 | ((k & 1) << 1) | (((k >> 1) & 1) << 2);  // + side of the x plane
      const double derivative = (vu[m] - vd[m]) / (2 * eps);
      EXPECT_NEAR(-derivative, area[k], 1e-6) << t << " " << k;
    }
  }
}

// The combined split (volumes and cut-face areas sharing their arctangents) against the separate
// reference formulas: volumes against the box volumes, areas against discSplitAreas; random
// offsets plus planes through the centre, grazing the sphere and at +-0.
TEST(SphereBox, CombinedSplitMatchesBoxVolumesAndDiscAreas) {
  Rng rng(23);
  const double r = 1.7e-3;
  const double v = sphereVolume(r);
  const double special[] = {0.0, -0.0, 1e-15 * r, -1e-9 * r, 0.5 * r, -0.5 * r, 0.7071 * r,
                            r * (1 - 1e-9), -r * (1 - 1e-12), 0.999 * r};
  for (int t = 0; t < 3000; ++t) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) {
      p[a] = (t % 3 == 0) ? special[static_cast<int>(uniform(rng, 0.0, 9.999))] : uniform(rng, -r, r);
    }
    const std::array<bool, 3> split = {(t & 1) != 0, (t & 2) != 0, (t & 4) != 0};
    std::array<double, 8> volume;
    std::array<std::array<double, 4>, 3> area;
    for (auto& row : area) row.fill(-1.0);  // sentinel: every entry is written
    sphereSplitPieces(r, p, split, volume, area);
    double sum = 0.0;
    for (int m = 0; m < 8; ++m) {
      Vec3 lo, hi;
      if (!pieceBox(p, split, m, lo, hi)) {
        EXPECT_EQ(volume[m], 0.0);
        continue;
      }
      EXPECT_NEAR(volume[m], sphereBoxVolume(Vec3::Zero(), r, lo, hi), kRel * v) << t << " " << m;
      sum += volume[m];
    }
    EXPECT_NEAR(sum, v, kRel * v) << t;
    for (int a = 0; a < 3; ++a) {
      if (!split[a]) {
        for (double x : area[a]) EXPECT_EQ(x, 0.0);
        continue;
      }
      const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;
      const double rho = std::sqrt(std::max((r - p[a]) * (r + p[a]), 0.0));
      const auto ref = discSplitAreas(rho, {p[b], p[c]}, {split[b], split[c]});
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(area[a][k], ref[k], kRel * kPi * r * r) << t << " " << a << " " << k;
      }
    }
  }
}

// The branch-free arctangent of the split against std::atan2: within one ulp, on random legs of
// every ratio (across its reduction intervals 7/16, 11/16, 1 and their inverses) and the edges.
TEST(SphereBox, NonNegativeArctangentMatchesStdAtan2) {
  Rng rng(31);
  auto ulps = [](double a, double b) {
    std::int64_t ia, ib;
    std::memcpy(&ia, &a, sizeof a);
    std::memcpy(&ib, &b, sizeof b);
    return ia > ib ? ia - ib : ib - ia;
  };
  const double ratios[] = {0.0, 1e-300, 1e-12, 0.4375, 0.6875, 1.0, 1.0 / 0.6875, 1.0 / 0.4375, 1e12};
  for (int t = 0; t < 200000; ++t) {
    const double x = uniform(rng, 0.0, 2.0e-3);
    double y = x * std::exp(uniform(rng, -8.0, 8.0));
    if (t % 5 == 0) y = x * ratios[t / 5 % 9] * (1.0 + 1e-9 * uniform(rng, -1.0, 1.0));
    EXPECT_LE(ulps(atan2NonNegative(y, x), std::atan2(y, x)), 1) << y << " " << x;
    EXPECT_LE(ulps(atan2NonNegative(x, y), std::atan2(x, y)), 1) << x << " " << y;
  }
  EXPECT_EQ(atan2NonNegative(0.0, 0.0), 0.0);
  EXPECT_EQ(atan2NonNegative(0.0, 1.0), 0.0);
  EXPECT_EQ(atan2NonNegative(1.0, 0.0), std::atan2(1.0, 0.0));
  EXPECT_EQ(atan2NonNegative(2.0, 2.0), std::atan2(2.0, 2.0));
}

}  // namespace
}  // namespace qs::core
