// Colour maps: the range ends map to the table's end colours, sequential maps rise in CIE L*
// from end to end, the diverging map rises to a light middle and falls again, ranges resolve.
#include <gtest/gtest.h>

#include <cmath>

#include "render/colormap.h"

namespace qs::render {
namespace {

void expectColor(const Color& c, const float* rgb) {
  EXPECT_FLOAT_EQ(c.r, rgb[0]);
  EXPECT_FLOAT_EQ(c.g, rgb[1]);
  EXPECT_FLOAT_EQ(c.b, rgb[2]);
}

TEST(ColorMap, RangeEndsMapToEndColours) {
  for (int m = 0; m < kColorMapCount; ++m) {
    const ColorMap map = static_cast<ColorMap>(m);
    SCOPED_TRACE(colorMapName(map));
    expectColor(mapColor(map, 0.0), kColorMapTables[m][0]);
    expectColor(mapColor(map, 1.0), kColorMapTables[m][kColorMapSize - 1]);
    expectColor(mapColor(map, -3.0), kColorMapTables[m][0]);   // clamped
    expectColor(mapColor(map, 7.0), kColorMapTables[m][kColorMapSize - 1]);
    const ColorScale scale{map, -2.0, 6.0};
    expectColor(mapValue(scale, -2.0), kColorMapTables[m][0]);
    expectColor(mapValue(scale, 6.0), kColorMapTables[m][kColorMapSize - 1]);
  }
}

TEST(ColorMap, KnownEndColours) {
  // Viridis runs from dark purple to yellow; cool-warm from Moreland's blue to his red.
  const Color v0 = mapColor(ColorMap::kViridis, 0.0), v1 = mapColor(ColorMap::kViridis, 1.0);
  EXPECT_NEAR(v0.r, 0.267004, 1e-6);
  EXPECT_NEAR(v0.b, 0.329415, 1e-6);
  EXPECT_NEAR(v1.r, 0.993248, 1e-6);
  EXPECT_NEAR(v1.g, 0.906157, 1e-6);
  const Color c0 = mapColor(ColorMap::kCoolWarm, 0.0), c1 = mapColor(ColorMap::kCoolWarm, 1.0);
  EXPECT_NEAR(c0.r * 255, 59, 0.5);
  EXPECT_NEAR(c0.g * 255, 76, 0.5);
  EXPECT_NEAR(c0.b * 255, 192, 0.5);
  EXPECT_NEAR(c1.r * 255, 180, 0.5);
  EXPECT_NEAR(c1.g * 255, 4, 0.5);
  EXPECT_NEAR(c1.b * 255, 38, 0.5);
}

TEST(ColorMap, SequentialMapsAreMonotoneInLightness) {
  for (ColorMap map : {ColorMap::kViridis, ColorMap::kMagma, ColorMap::kInferno,
                       ColorMap::kPlasma, ColorMap::kGray}) {
    SCOPED_TRACE(colorMapName(map));
    double prev = -1.0;
    for (int i = 0; i < kColorMapSize; ++i) {
      const double l = lightness(mapColor(map, i / 255.0));
      EXPECT_GT(l, prev) << "entry " << i;
      prev = l;
    }
  }
}

TEST(ColorMap, DivergingMapRisesToLightMiddleThenFalls) {
  const int mid = kColorMapSize / 2;
  double prev = -1.0;
  for (int i = 0; i < mid; ++i) {
    const double l = lightness(mapColor(ColorMap::kCoolWarm, i / 255.0));
    EXPECT_GT(l, prev) << "entry " << i;
    prev = l;
  }
  for (int i = mid; i < kColorMapSize; ++i) {
    const double l = lightness(mapColor(ColorMap::kCoolWarm, i / 255.0));
    EXPECT_LT(l, prev + 0.5) << "entry " << i;  // the two middle entries straddle the peak
    prev = l;
  }
  // The middle is near-white grey (L* about 88), the ends much darker.
  EXPECT_GT(lightness(mapColor(ColorMap::kCoolWarm, 0.5)), 85.0);
  EXPECT_LT(lightness(mapColor(ColorMap::kCoolWarm, 0.0)), 60.0);
  EXPECT_LT(lightness(mapColor(ColorMap::kCoolWarm, 1.0)), 60.0);
}

TEST(ColorMap, LightnessOfKnownColours) {
  EXPECT_NEAR(lightness({0, 0, 0, 1}), 0.0, 1e-9);
  EXPECT_NEAR(lightness({1, 1, 1, 1}), 100.0, 1e-3);
  EXPECT_NEAR(lightness({0.5f, 0.5f, 0.5f, 1}), 53.39, 0.05);  // sRGB 50 % grey
}

TEST(ColorMap, AutoRange) {
  double lo = 0, hi = 0;
  autoRange({3.0f, -1.0f, NAN, 2.0f}, ColorMap::kViridis, lo, hi);
  EXPECT_DOUBLE_EQ(lo, -1.0);
  EXPECT_DOUBLE_EQ(hi, 3.0);
  autoRange({3.0f, -1.0f, 2.0f}, ColorMap::kCoolWarm, lo, hi);  // symmetric about 0
  EXPECT_DOUBLE_EQ(lo, -3.0);
  EXPECT_DOUBLE_EQ(hi, 3.0);
  autoRange({2.0f, 2.0f}, ColorMap::kViridis, lo, hi);  // flat: a range around the value
  EXPECT_LT(lo, 2.0);
  EXPECT_GT(hi, 2.0);
}

TEST(ColorMap, NamesRoundTrip) {
  for (int m = 0; m < kColorMapCount; ++m) {
    ColorMap back = ColorMap::kGray;
    ASSERT_TRUE(parseColorMap(colorMapName(static_cast<ColorMap>(m)), back));
    EXPECT_EQ(static_cast<int>(back), m);
  }
  ColorMap x;
  EXPECT_FALSE(parseColorMap("jet", x));
}

}  // namespace
}  // namespace qs::render
