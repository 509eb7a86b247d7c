#include "render/chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/ticks.h"

namespace qs::render {

namespace {

// The legend's entries laid out left to right in rows no wider than `width`: x offset and row
// of each entry.
struct LegendSlot {
  float x = 0.0f;
  int row = 0;
};

}  // namespace

void drawChart(Canvas& canvas, const PixelRect& rect, const ChartSpec& spec,
               const std::vector<ChartSeries>& series, const ChartStyle& style, std::vector<float>& points) {
  Font& font = canvas.font();
  const float fs = style.text_px;
  const float lh = font.lineHeight(fs);
  const float th = font.lineHeight(style.title_px);
  const float gap = std::round(0.4f * fs);

  // Data range in display units.
  AxisRange xr, yr;
  seriesRanges(series, spec.x_scale, spec.y_scale, xr, yr);
  const bool data = plotRanges(xr, yr, spec.x_from_zero, spec.y_from_zero);
  // A path (x not time) gets room at its right too, so that its latest point is never on the
  // frame.
  if (!spec.x_is_time && data) xr.hi += 0.05 * (xr.hi - xr.lo);

  // The y title goes at the right of the title's line when both fit, else first in the row
  // under it; the legend follows in rows above the frame: swatch, label, gap.
  const float title_w = font.measure(spec.title, style.title_px).width;
  const float ylab_w = font.measure(spec.y_label, fs).width;
  const bool ylab_own_row = title_w + fs + ylab_w > rect.w;
  const float swatch = std::round(1.4f * fs);
  std::vector<LegendSlot> slots(series.size());
  int legend_rows = ylab_own_row ? 1 : 0;
  {
    bool named = false;
    for (const ChartSeries& s : series) named |= !s.label.empty();
    float x = ylab_own_row ? ylab_w + 2.0f * gap : 0.0f;
    int row = 0;
    for (std::size_t i = 0; named && i < series.size(); ++i) {
      const float w = swatch + gap + font.measure(series[i].label, fs).width;
      if (x > 0.0f && x + w > rect.w) {
        x = 0.0f;
        ++row;
      }
      slots[i] = {x, row};
      x += w + 2.0f * gap;
      legend_rows = row + 1;
    }
  }

  // Frame: left of it the y tick labels (as wide as the widest), under it the x tick labels and
  // the x title.
  char buf[64];
  PixelRect f;
  f.y = std::round(rect.y + th + gap + legend_rows * lh + (legend_rows ? gap : 0.0f));
  f.h = std::round(rect.bottom() - 2.0f * lh - gap - f.y);
  const int ny = std::max(2, static_cast<int>(f.h / (2.2f * lh)));
  const double ys = niceStep(yr.hi - yr.lo, ny);
  float tick_w = 0.0f;
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    formatTick(buf, sizeof buf, v, ys);
    tick_w = std::max(tick_w, font.measure(buf, fs).width);
  }
  f.x = std::round(rect.x + tick_w + gap);
  f.w = std::round(rect.right() - 0.5f * fs - f.x);
  if (f.w < 20.0f || f.h < 20.0f) return;

  canvas.text(rect.x, rect.y, spec.title, style.title_px, style.text);
  if (ylab_own_row) {
    canvas.text(rect.x, rect.y + th + gap, spec.y_label, fs, style.text);
  } else {
    canvas.text(rect.right() - ylab_w, rect.y + th - lh, spec.y_label, fs, style.text);
  }
  for (std::size_t i = 0; i < series.size() && legend_rows; ++i) {
    if (series[i].label.empty()) continue;
    const float ly = rect.y + th + gap + slots[i].row * lh;
    const float lx = rect.x + slots[i].x;
    const float sw = std::max(3.0f, style.line_width);  // its round ends inside the swatch
    canvas.line(lx + 0.5f * sw, ly + 0.5f * lh, lx + swatch - 0.5f * sw, ly + 0.5f * lh, sw, series[i].color);
    canvas.text(lx + swatch + gap, ly, series[i].label, fs, style.text);
  }

  auto X = [&](double v) { return static_cast<float>(f.x + (v - xr.lo) / (xr.hi - xr.lo) * f.w); };
  auto Y = [&](double v) { return static_cast<float>(f.bottom() - (v - yr.lo) / (yr.hi - yr.lo) * f.h); };

  // Ticks and grid.
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    const float y = std::round(Y(v)) + 0.5f;
    canvas.line(f.x, y, f.right(), y, 1.0f, style.faint);
    formatTick(buf, sizeof buf, v, ys);
    const float w = font.measure(buf, fs).width;
    canvas.text(f.x - gap - w, y - 0.5f * lh, buf, fs, style.text);
  }
  float last_label_right = -1e9f;
  const int nx = std::max(2, static_cast<int>(f.w / (4.5f * fs)));
  const double xs = niceStep(xr.hi - xr.lo, nx);
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9 * xs; v += xs) {
    const float x = std::round(X(v)) + 0.5f;
    canvas.line(x, f.y, x, f.bottom(), 1.0f, style.faint);
    formatTick(buf, sizeof buf, v, xs);
    const float w = font.measure(buf, fs).width;
    // Labels that would overlap the previous one or leave the plot are left out.
    const float lx = std::clamp(x - 0.5f * w, rect.x, rect.right() - w);
    if (lx < last_label_right + 0.5f * fs) continue;
    canvas.text(lx, f.bottom() + 0.2f * gap, buf, fs, style.text);
    last_label_right = lx + w;
  }
  if (spec.zero_line && yr.lo < 0.0 && yr.hi > 0.0) {
    canvas.line(f.x, Y(0.0), f.right(), Y(0.0), 1.0f, {0.8f, 0.8f, 0.8f, 0.5f});
  }
  const float xlab_w = font.measure(spec.x_label, fs).width;
  canvas.text(f.x + 0.5f * (f.w - xlab_w), f.bottom() + lh, spec.x_label, fs, style.text);

  // "Now": the latest time as a vertical line.
  double x_now = -1e300;
  for (const ChartSeries& s : series) {
    if (s.x && !s.x->empty()) x_now = std::max(x_now, s.x->back() * spec.x_scale);
  }
  if (spec.x_is_time && data) canvas.line(X(x_now), f.y, X(x_now), f.bottom(), 1.0f, {1.0f, 1.0f, 1.0f, 0.35f});

  // The curves, clipped to the frame; at most ~2 points per pixel column.
  canvas.setClip(f);
  for (const ChartSeries& s : series) {
    if (!s.x || !s.y) continue;
    const std::size_t n = std::min(s.x->size(), s.y->size());
    points.clear();
    auto flush = [&] {
      canvas.polyline(points.data(), points.size() / 2, style.line_width, s.color);
      points.clear();
    };
    walkPoints(
        s, f.w,
        [&](double xv, double yv) {
          points.push_back(X(xv * spec.x_scale));
          points.push_back(Y(yv * spec.y_scale));
        },
        flush);
    flush();
    if (n > 0 && std::isfinite((*s.y)[n - 1]) && std::isfinite((*s.x)[n - 1])) {
      canvas.disc(X((*s.x)[n - 1] * spec.x_scale), Y((*s.y)[n - 1] * spec.y_scale), 0.3f * fs, s.color);
    }
  }
  canvas.clearClip();
  canvas.strokeRect(f, 1.0f, style.frame);
  if (!data) {
    const char* msg = "no data yet";
    const float w = font.measure(msg, fs).width;
    canvas.text(f.x + 0.5f * (f.w - w), f.y + 0.5f * (f.h - lh), msg, fs, style.faint);
  }
}

}  // namespace qs::render
