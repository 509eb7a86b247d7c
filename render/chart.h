// Line plots on the CPU canvas (render/canvas.h), for the film frames: a title line, a frame with
// nice ticks (render/ticks.h) and their labels, the axis titles with units, one polyline per
// series, a legend above the frame (where it never covers the curves' latest points) and a
// marker for "now": a dot on each series' latest point and, for plots against time, a faint
// vertical line there. Values are drawn as value * scale, so the axes read in the units the
// labels name. NaNs break a line.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "render/canvas.h"

namespace qs::render {

struct ChartSeries {
  std::string label;              // legend entry (none drawn when every label is empty)
  Color color = {1.0f, 1.0f, 1.0f, 1.0f};
  const std::vector<double>* x = nullptr;
  const std::vector<double>* y = nullptr;
};

struct ChartSpec {
  std::string title;     // e.g. "(a) shear displacement"
  std::string x_label;   // with unit, e.g. "t (s)"
  std::string y_label;   // with unit, e.g. "u (kPa)"
  double x_scale = 1.0;
  double y_scale = 1.0;
  bool zero_line = false;    // a line at y = 0
  bool x_from_zero = false;  // the x range starts at 0
  bool y_from_zero = false;  // the y range holds 0
  bool x_is_time = true;     // "now" is also a vertical line at the latest x
};

struct ChartStyle {
  float text_px = 13.0f;       // tick labels, legend
  float title_px = 14.0f;
  float line_width = 2.0f;
  Color text = {0.88f, 0.88f, 0.88f, 1.0f};
  Color faint = {0.5f, 0.5f, 0.5f, 0.35f};
  Color frame = {0.65f, 0.65f, 0.65f, 1.0f};
};

// Draws the plot inside `rect`; polyline points go through `points`, reused between calls.
void drawChart(Canvas& canvas, const PixelRect& rect, const ChartSpec& spec,
               const std::vector<ChartSeries>& series, const ChartStyle& style, std::vector<float>& points);

}  // namespace qs::render
