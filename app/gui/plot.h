// Line plots drawn with ImGui's draw list (no plotting library is packaged on Debian 12): a
// frame, "nice" ticks (1, 2, 5 x 10^k) with labels, axis titles with units, a legend, and one
// polyline per series. Values are plotted as value * scale, so the axes read in the units the
// label names (e.g. Pa shown as kPa with scale 1e-3). NaNs break a line.
#pragma once

#include <string>
#include <vector>

#include <imgui.h>

namespace qs::app {

struct PlotSeries {
  std::string label;                    // legend entry
  ImU32 color = IM_COL32_WHITE;
  const std::vector<double>* x = nullptr;
  const std::vector<double>* y = nullptr;
};

struct PlotSpec {
  std::string title;     // above the frame
  std::string x_label;   // with unit, e.g. "time (s)"
  std::string y_label;   // with unit, e.g. "u (kPa)"
  double x_scale = 1.0;
  double y_scale = 1.0;
  bool mark_last = false;    // a dot on each series' latest point (the stress path's "now")
  bool zero_line = false;    // a faint line at y = 0
  bool x_from_zero = false;  // the x range starts at 0 (e.g. mean effective stress)
  bool y_from_zero = false;  // the y range includes 0
  float line_width = 2.0f;
};

// Draws the plot into the current ImGui window, taking `size` pixels of layout.
void drawPlot(const PlotSpec& spec, const std::vector<PlotSeries>& series, ImVec2 size);

}  // namespace qs::app
