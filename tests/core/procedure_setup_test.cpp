// The procedures' set-up functions: the seed's grid placement (eight elements per cell, no
// overlaps), the element types from a packed specimen, and the loading plate's weight factor.
#include <gtest/gtest.h>

#include <numbers>

#include "core/procedure.h"

namespace qs::core {
namespace {

TEST(ProcedureSetup, LatticePlacesEightPerCellWithoutOverlap) {
  LatticeSpec spec;
  spec.cells = {3, 2, 4};
  spec.spacing = 2.7e-3;
  spec.radii = {1.0e-3, 0.15e-3, 0.7e-3, 1.3e-3};
  State state;
  Rng rng(5);
  placeLattice(state, spec, rng);
  ASSERT_EQ(state.size(), 8u * 3 * 2 * 4);
  std::vector<int> per_cell(3 * 2 * 4, 0);
  const double w = 2.0 * spec.spacing;
  for (std::size_t i = 0; i < state.size(); ++i) {
    const Vec3& x = state.x[i];
    EXPECT_LE(state.radius[i], 1.3e-3);
    EXPECT_GE(state.radius[i], 0.7e-3);
    const int a = static_cast<int>(x.x() / w), b = static_cast<int>(x.y() / w), c = static_cast<int>(x.z() / w);
    ASSERT_TRUE(a >= 0 && a < 3 && b >= 0 && b < 2 && c >= 0 && c < 4);
    ++per_cell[a + 3 * (b + 2 * c)];
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GT((state.x[j] - x).norm(), state.radius[i] + state.radius[j]);
    }
  }
  for (int n : per_cell) EXPECT_EQ(n, 8);
}

TEST(ProcedureSetup, TypesFollowSeedFigure7WithPrecedence) {
  State state;
  addParticle(state, Vec3(0.0, 0.005, 0.0010), 1.0e-3, 2650.0);  // touches the base
  addParticle(state, Vec3(0.0, 0.0005, 0.0011), 1.0e-3, 2650.0); // base and side: base wins
  addParticle(state, Vec3(0.0, 0.005, 0.020), 1.0e-3, 2650.0);   // plate
  addParticle(state, Vec3(0.0, 0.0005, 0.020), 1.0e-3, 2650.0);  // plate and side: plate wins
  addParticle(state, Vec3(0.0, 0.0015, 0.010), 1.0e-3, 2650.0);  // low side
  addParticle(state, Vec3(0.0, 0.0090, 0.010), 1.0e-3, 2650.0);  // high side
  addParticle(state, Vec3(0.0, 0.0050, 0.010), 1.0e-3, 2650.0);  // interior
  TypeRule rule;
  rule.base_tolerance = 0.2e-3;
  rule.plate_level = 0.018;
  rule.y_low = 0.0;
  rule.y_high = 0.010;
  rule.y_c = 2.0e-3;
  assignElementTypes(state, rule);
  const std::vector<ElementType> want = {ElementType::kBasePlate,    ElementType::kBasePlate,
                                         ElementType::kLoadingPlate, ElementType::kLoadingPlate,
                                         ElementType::kSideLow,      ElementType::kSideHigh,
                                         ElementType::kInterior};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(state.type[i], want[i]) << i;
}

// Interior elements out beyond a side (between its elements) join it; the rest keep their
// types, and nothing leaves a side.
TEST(ProcedureSetup, InteriorElementsOutBeyondASideJoinIt) {
  State state;
  const std::vector<std::pair<double, ElementType>> at = {
      {-0.1e-3, ElementType::kInterior},   // out beyond y = 0
      {0.5e-3, ElementType::kInterior},    // within the side band, but inside: stays
      {10.2e-3, ElementType::kInterior},   // out beyond y = 10 mm
      {-0.5e-3, ElementType::kLoadingPlate},
      {-0.3e-3, ElementType::kBasePlate},
      {5.0e-3, ElementType::kSideLow},     // a side element deep inside stays one
  };
  for (const auto& [y, t] : at) addParticle(state, Vec3(1e-3, y, 3e-3), 1.0e-3, 2650.0, t);
  TypeRule rule;
  rule.y_low = 0.0;
  rule.y_high = 0.010;
  rule.y_c = 2.0e-3;
  std::vector<std::uint32_t> joined = {99};
  joinSides(state, rule, joined);
  EXPECT_EQ(joined, (std::vector<std::uint32_t>{0, 2}));
  const std::vector<ElementType> want = {ElementType::kSideLow,      ElementType::kInterior,
                                         ElementType::kSideHigh,     ElementType::kLoadingPlate,
                                         ElementType::kBasePlate,    ElementType::kSideLow};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(state.type[i], want[i]) << i;
  joinSides(state, rule, joined);
  EXPECT_TRUE(joined.empty());
}

// The bed's surface: the elements no other element covers from above, in plan, across the
// periodic x axis too.
TEST(ProcedureSetup, SurfaceElementsAreThoseNothingCoversFromAbove) {
  Domain d;
  d.lo = Vec3::Zero();
  d.hi = Vec3(0.02, 0.02, 0.02);
  d.periodic = {true, false, false};
  State s;
  addParticle(s, Vec3(0.005, 0.005, 0.001), 1e-3, 2650.0);   // 0: under 1
  addParticle(s, Vec3(0.0055, 0.0052, 0.003), 1e-3, 2650.0); // 1: top of its column
  addParticle(s, Vec3(0.012, 0.005, 0.001), 1e-3, 2650.0);   // 2: alone, on the surface
  addParticle(s, Vec3(0.0195, 0.015, 0.001), 1e-3, 2650.0);  // 3: under 4 across x = 0
  addParticle(s, Vec3(0.0004, 0.0152, 0.002), 1e-3, 2650.0); // 4: on the surface
  addParticle(s, Vec3(0.005, 0.0085, 0.0012), 1e-3, 2650.0); // 5: beside 1 (3.3 mm off): free
  const std::vector<std::uint32_t> top = surfaceElements(s, d);
  EXPECT_EQ(top, (std::vector<std::uint32_t>{1, 2, 4, 5}));
}

TEST(ProcedureSetup, PlateWeightGivesVerticalStressNetOfBuoyancy) {
  State state;
  addParticle(state, Vec3(0, 0, 0), 1.0e-3, 2650.0, ElementType::kLoadingPlate);
  addParticle(state, Vec3(0, 0, 0), 1.2e-3, 2650.0, ElementType::kLoadingPlate);
  addParticle(state, Vec3(0, 0, 0), 1.0e-3, 2650.0, ElementType::kInterior);
  const double area = 1.0e-4, g = 9.81, rho_w = 1000.0, sigma = 20.0e3;
  const double f = plateWeightFactor(state, sigma, area, g, rho_w);
  const double m = state.mass[0] + state.mass[1];
  const double v = 4.0 / 3.0 * std::numbers::pi * (1.0e-9 + 1.728e-9);
  EXPECT_NEAR((f * m - rho_w * v) * g / area, sigma, 1e-9 * sigma);
  EXPECT_NEAR(projectedArea(state, ElementType::kLoadingPlate), std::numbers::pi * (1.0e-6 + 1.44e-6), 1e-18);
}

}  // namespace
}  // namespace qs::core
