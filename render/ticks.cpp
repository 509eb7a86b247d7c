#include "render/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace qs::render {

void AxisRange::add(double v) {
  if (!std::isfinite(v)) return;
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

void padRange(AxisRange& r) {
  if (r.empty()) {
    r.lo = 0.0;
    r.hi = 1.0;
    return;
  }
  const double span = r.hi - r.lo;
  const double m = span > 0.0 ? 0.05 * span : (r.lo != 0.0 ? std::abs(r.lo) * 0.1 : 1.0);
  r.lo -= m;
  r.hi += m;
}

bool plotRanges(AxisRange& x, AxisRange& y, bool x_from_zero, bool y_from_zero) {
  if (x_from_zero && !x.empty()) x.lo = std::min(x.lo, 0.0);
  if (y_from_zero && !y.empty()) {
    y.lo = std::min(y.lo, 0.0);
    y.hi = std::max(y.hi, 0.0);
  }
  const bool data = !x.empty();
  padRange(y);
  if (!data) {
    x.lo = 0.0;
    x.hi = 1.0;
  } else if (x.hi - x.lo <= 0.0) {
    padRange(x);
  }
  return data;
}

double niceStep(double span, int target) {
  if (!(span > 0.0) || target < 1) return 1.0;
  const double raw = span / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : (f < 3.5 ? 2.0 : (f < 7.5 ? 5.0 : 10.0));
  return nice * mag;
}

void formatTick(char* buf, std::size_t n, double v, double step) {
  if (std::abs(v) < step * 1e-6) v = 0.0;
  const int decimals = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 6);
  if (std::abs(v) >= 1e5 || (std::abs(v) > 0.0 && std::abs(v) < 1e-4)) {
    std::snprintf(buf, n, "%.1e", v);
  } else {
    std::snprintf(buf, n, "%.*f", decimals, v);
  }
}

}  // namespace qs::render
