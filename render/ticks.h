// Axis arithmetic shared by every plot (the window's ImGui plots and the film's canvas plots):
// a data range that ignores non-finite values, its 5 % padding, "nice" tick steps (1, 2 or
// 5 x 10^k), tick labels with as many decimals as the step needs, and the walk over a series'
// points that both draw. A series is anything with `x` and `y`, pointers to vectors of double.
#pragma once

#include <cstddef>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace qs::render {

struct AxisRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v);  // non-finite values are left out
  bool empty() const { return !(lo <= hi); }
};

// Pads a range by 5 % of its span on each side (a flat one by a tenth of its value, or 1 about
// 0); an empty one becomes [0, 1].
void padRange(AxisRange& r);

// The plot ranges from the data ranges in display units: y padded (and holding 0 when
// y_from_zero), x starting at 0 when x_from_zero, padded only when flat, [0, 1] without data.
// Returns false when there was no data.
bool plotRanges(AxisRange& x, AxisRange& y, bool x_from_zero, bool y_from_zero);

// The tick step for a range of `span` with about `target` ticks: 1, 2 or 5 x 10^k.
double niceStep(double span, int target);

// A tick label for value `v` on an axis stepping by `step` ("0.25", "-3", "1.0e+05").
void formatTick(char* buf, std::size_t n, double v, double step);

// The series' data ranges in display units (value * scale); points whose y is not finite are
// left out.
template <class Series>
void seriesRanges(const std::vector<Series>& series, double x_scale, double y_scale, AxisRange& x, AxisRange& y) {
  for (const Series& s : series) {
    if (!s.x || !s.y) continue;
    const std::size_t n = std::min(s.x->size(), s.y->size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite((*s.y)[i])) continue;
      x.add((*s.x)[i] * x_scale);
      y.add((*s.y)[i] * y_scale);
    }
  }
}

// Walks a series' points at about two per pixel column of a plot `columns` wide, always ending
// on the latest: point(x, y) for each finite one (unscaled), gap() where a non-finite one breaks
// the line.
template <class Series, class Point, class Gap>
void walkPoints(const Series& s, float columns, Point&& point, Gap&& gap) {
  if (!s.x || !s.y) return;
  const std::size_t n = std::min(s.x->size(), s.y->size());
  const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(std::max(1.0f, 2.0f * columns)));
  for (std::size_t i = 0; i < n; i += stride) {
    const std::size_t k = (i + stride >= n) ? n - 1 : i;
    const double xv = (*s.x)[k], yv = (*s.y)[k];
    if (!std::isfinite(yv) || !std::isfinite(xv)) {
      gap();
    } else {
      point(xv, yv);
    }
    if (k == n - 1) break;
  }
}

}  // namespace qs::render
