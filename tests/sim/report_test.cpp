// The closed forms the reports compare against: Terzaghi's degree of consolidation (its
// tabulated values and both limits) and Seed, Martin & Lysmer's pore-pressure curve.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "app/sim/report.h"

namespace qs::app {
namespace {

TEST(Terzaghi, DegreeOfConsolidationMatchesTheTableAndItsLimits) {
  // Tabulated U(T_v) for a uniform initial excess pressure (e.g. Craig's Soil Mechanics, table 4.1).
  const std::pair<double, double> table[] = {{0.008, 0.10}, {0.031, 0.20}, {0.071, 0.30}, {0.126, 0.40},
                                             {0.197, 0.50}, {0.287, 0.60}, {0.403, 0.70}, {0.567, 0.80},
                                             {0.848, 0.90}};
  for (const auto& [tv, u] : table) EXPECT_NEAR(terzaghiU(tv), u, 0.005) << tv;  // T_v rounded to 3 places
  // Early: U = 2 sqrt(T/pi) (the half-space); late: 1 - 8/pi^2 exp(-pi^2 T/4).
  EXPECT_NEAR(terzaghiU(1e-4), 2.0 * std::sqrt(1e-4 / std::numbers::pi), 1e-6);
  const double late = 1.0 - 8.0 / (std::numbers::pi * std::numbers::pi) * std::exp(-std::numbers::pi * std::numbers::pi / 4.0 * 2.0);
  EXPECT_NEAR(terzaghiU(2.0), late, 1e-9);
  EXPECT_EQ(terzaghiU(0.0), 0.0);
}

TEST(SeedCurve, PassesThroughItsEndsAndMiddle) {
  EXPECT_EQ(seedRu(0.0, 0.7), 0.0);
  EXPECT_EQ(seedRu(1.0, 0.7), 1.0);
  EXPECT_EQ(seedRu(1.5, 0.7), 1.0);
  // r_u = 1/2 where 2 x^(1/alpha) - 1 = 0: x = 0.5^alpha.
  EXPECT_NEAR(seedRu(std::pow(0.5, 0.7), 0.7), 0.5, 1e-12);
  // alpha = 1: r_u = 1/2 + arcsin(2x - 1)/pi.
  EXPECT_NEAR(seedRu(0.25, 1.0), 0.5 + std::asin(-0.5) / std::numbers::pi, 1e-12);
  double last = 0.0;
  for (int k = 1; k <= 100; ++k) {
    const double r = seedRu(k / 100.0, 0.7);
    EXPECT_GT(r, last);
    last = r;
  }
}

}  // namespace
}  // namespace qs::app
