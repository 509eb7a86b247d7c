#include "render/colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qs::render {

namespace {
constexpr std::array<const char*, kColorMapCount> kNames = {"viridis", "coolwarm", "magma",
                                                            "inferno", "plasma",   "gray"};
}  // namespace

const std::array<Color, kTypeColorCount> kTypeColors = {{
    {0.82f, 0.71f, 0.50f, 1.0f},  // interior: sand
    {0.38f, 0.38f, 0.42f, 1.0f},  // base plate: dark grey
    {0.30f, 0.50f, 0.78f, 1.0f},  // loading plate: steel blue
    {0.80f, 0.33f, 0.28f, 1.0f},  // side low: brick red
    {0.42f, 0.70f, 0.36f, 1.0f},  // side high: green
}};
const std::array<const char*, kTypeColorCount> kTypeNames = {"interior", "base plate",
                                                             "loading plate", "side y-",
                                                             "side y+"};

const char* colorMapName(ColorMap map) { return kNames[static_cast<int>(map)]; }

bool parseColorMap(const std::string& name, ColorMap& map) {
  for (int i = 0; i < kColorMapCount; ++i) {
    if (name == kNames[i]) {
      map = static_cast<ColorMap>(i);
      return true;
    }
  }
  return false;
}

bool isDiverging(ColorMap map) { return map == ColorMap::kCoolWarm; }

Color mapColor(ColorMap map, double t) {
  if (!(t > 0.0)) t = 0.0;  // also NaN
  if (t > 1.0) t = 1.0;
  const float(*table)[3] = kColorMapTables[static_cast<int>(map)];
  const double u = t * (kColorMapSize - 1);
  const int i = std::min(static_cast<int>(u), kColorMapSize - 2);
  const float f = static_cast<float>(u - i);
  Color c;
  c.r = table[i][0] + f * (table[i + 1][0] - table[i][0]);
  c.g = table[i][1] + f * (table[i + 1][1] - table[i][1]);
  c.b = table[i][2] + f * (table[i + 1][2] - table[i][2]);
  return c;
}

Color mapValue(const ColorScale& scale, double value) {
  const double span = scale.hi - scale.lo;
  const double t = span != 0.0 ? (value - scale.lo) / span : 0.5;
  return mapColor(scale.map, t);
}

void autoRange(const std::vector<float>& values, ColorMap map, double& lo, double& hi) {
  double a = std::numeric_limits<double>::infinity();
  double b = -a;
  for (float v : values) {
    if (!std::isfinite(v)) continue;
    a = std::min(a, static_cast<double>(v));
    b = std::max(b, static_cast<double>(v));
  }
  if (a > b) {
    lo = hi = 0.0;
    return;
  }
  if (isDiverging(map)) {
    const double m = std::max(std::abs(a), std::abs(b));
    a = -m;
    b = m;
  }
  if (b - a <= 0.0) {
    const double w = std::max(std::abs(a), 1.0) * 0.5;
    a -= w;
    b += w;
  }
  lo = a;
  hi = b;
}

double lightness(const Color& c) {
  auto lin = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double y = 0.2126729 * lin(c.r) + 0.7151522 * lin(c.g) + 0.0721750 * lin(c.b);
  const double e = 216.0 / 24389.0;
  const double k = 24389.0 / 27.0;
  return y > e ? 116.0 * std::cbrt(y) - 16.0 : k * y;
}

}  // namespace qs::render
