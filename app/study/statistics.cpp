#include "app/study/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qs::app {

double studentT975(int dof) {
  // Tabulated to dof 30; beyond it the Cornish-Fisher expansion about the normal 1.95996
  // (error below 1e-4 from 30 on).
  static const double table[] = {12.7062, 4.3027, 3.1824, 2.7764, 2.5706, 2.4469, 2.3646, 2.3060,
                                 2.2622,  2.2281, 2.2010, 2.1788, 2.1604, 2.1448, 2.1314, 2.1199,
                                 2.1098,  2.1009, 2.0930, 2.0860, 2.0796, 2.0739, 2.0687, 2.0639,
                                 2.0595,  2.0555, 2.0518, 2.0484, 2.0452, 2.0423};
  if (dof < 1) return std::numeric_limits<double>::quiet_NaN();
  if (dof <= 30) return table[dof - 1];
  const double z = 1.959964, n = dof;
  return z + (z * z * z + z) / (4.0 * n) + (5.0 * std::pow(z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * n * n);
}

Statistics statistics(const std::vector<double>& values) {
  Statistics s;
  double sum = 0.0;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (double v : values) {
    if (!std::isfinite(v)) {
      ++s.missing;
      continue;
    }
    ++s.n;
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (s.n == 0) {
    s.mean = s.sd = s.ci95 = s.min = s.max = nan;
    return s;
  }
  s.mean = sum / s.n;
  double ss = 0.0;
  for (double v : values) {
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  }
  s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  s.ci95 = s.n > 1 ? studentT975(s.n - 1) * s.sd / std::sqrt(static_cast<double>(s.n)) : nan;
  return s;
}

}  // namespace qs::app
