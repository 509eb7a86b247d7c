#include "app/gui/plot.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/ticks.h"

namespace qs::app {

using render::AxisRange;
using render::formatTick;
using render::niceStep;

void drawPlot(const PlotSpec& spec, const std::vector<PlotSeries>& series, ImVec2 size) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  const float fs = ImGui::GetFontSize();
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_Text);
  const ImU32 faint = IM_COL32(128, 128, 128, 70);
  const ImU32 frame = IM_COL32(160, 160, 160, 200);

  // Data range in display units.
  AxisRange xr, yr;
  render::seriesRanges(series, spec.x_scale, spec.y_scale, xr, yr);
  const bool no_data = !render::plotRanges(xr, yr, spec.x_from_zero, spec.y_from_zero);

  // Layout: title line, then the frame with tick labels left of and below it, the x title under.
  char buf[64];
  formatTick(buf, sizeof buf, -888.888, niceStep(yr.hi - yr.lo, 4));
  const float left = ImGui::CalcTextSize(buf).x + 0.6f * fs;
  // The legend in rows between the title and the frame, so that it never covers the curves
  // (their newest ends are at the right, where a legend inside the frame would sit); a single
  // series has none (the title names it).
  // Legend text at 0.8 of the font: three probes fit one row of a classroom panel.
  ImFont* font = ImGui::GetFont();
  const float legend_fs = 0.8f * fs;
  const float row = 1.0f * fs;
  std::vector<ImVec2> legend_at(series.size());
  int legend_rows = 0;
  {
    const float x_end = p0.x + size.x - 0.4f * fs;
    float x = p0.x + left;
    for (std::size_t i = 0; i < series.size() && series.size() > 1; ++i) {
      if (series[i].label.empty()) continue;
      const float w = 1.6f * fs + font->CalcTextSizeA(legend_fs, FLT_MAX, 0.0f, series[i].label.c_str()).x + 0.8f * fs;
      if (legend_rows == 0 || (x + w > x_end && x > p0.x + left)) {
        ++legend_rows;
        x = p0.x + left;
      }
      legend_at[i] = ImVec2(x, p0.y + 1.25f * fs + row * (legend_rows - 1));
      x += w;
    }
  }
  const ImVec2 a(p0.x + left, p0.y + 1.35f * fs + row * legend_rows);  // frame top left
  const ImVec2 b(p0.x + size.x - 0.4f * fs, p0.y + size.y - 2.5f * fs);  // frame bottom right
  if (b.x - a.x < 20.0f || b.y - a.y < 20.0f) return;
  dl->AddText(ImVec2(p0.x, p0.y), text, spec.title.c_str());
  // The y title goes at the top of the frame's left edge, right of the main title.
  const float title_w = ImGui::CalcTextSize(spec.title.c_str()).x;
  const ImVec2 ylab_sz = ImGui::CalcTextSize(spec.y_label.c_str());
  dl->AddText(ImVec2(std::max(p0.x + title_w + fs, b.x - ylab_sz.x), p0.y),
              IM_COL32(200, 200, 200, 255), spec.y_label.c_str());

  auto X = [&](double v) { return static_cast<float>(a.x + (v - xr.lo) / (xr.hi - xr.lo) * (b.x - a.x)); };
  auto Y = [&](double v) { return static_cast<float>(b.y - (v - yr.lo) / (yr.hi - yr.lo) * (b.y - a.y)); };

  // No filled background: blending a plot-sized rectangle is a real cost on llvmpipe, and the
  // panel colour under the grid reads as well.
  // Ticks and grid.
  const int ny = std::max(2, static_cast<int>((b.y - a.y) / (2.2f * fs)));
  const double ys = niceStep(yr.hi - yr.lo, ny);
  for (double v = std::ceil(yr.lo / ys) * ys; v <= yr.hi + 1e-9 * ys; v += ys) {
    const float y = Y(v);
    dl->AddLine(ImVec2(a.x, y), ImVec2(b.x, y), faint);
    formatTick(buf, sizeof buf, v, ys);
    const ImVec2 ts = ImGui::CalcTextSize(buf);
    dl->AddText(ImVec2(a.x - ts.x - 0.3f * fs, y - 0.5f * ts.y), text, buf);
  }
  const int nx = std::max(2, static_cast<int>((b.x - a.x) / (5.0f * fs)));
  const double xs = niceStep(xr.hi - xr.lo, nx);
  for (double v = std::ceil(xr.lo / xs) * xs; v <= xr.hi + 1e-9 * xs; v += xs) {
    const float x = X(v);
    dl->AddLine(ImVec2(x, a.y), ImVec2(x, b.y), faint);
    formatTick(buf, sizeof buf, v, xs);
    const ImVec2 ts = ImGui::CalcTextSize(buf);
    dl->AddText(ImVec2(x - 0.5f * ts.x, b.y + 0.15f * fs), text, buf);
  }
  if (spec.zero_line && yr.lo < 0.0 && yr.hi > 0.0) {
    dl->AddLine(ImVec2(a.x, Y(0.0)), ImVec2(b.x, Y(0.0)), IM_COL32(200, 200, 200, 120), 1.5f);
  }
  const ImVec2 xlab_sz = ImGui::CalcTextSize(spec.x_label.c_str());
  dl->AddText(ImVec2(0.5f * (a.x + b.x) - 0.5f * xlab_sz.x, b.y + 1.2f * fs),
              IM_COL32(200, 200, 200, 255), spec.x_label.c_str());

  // Lines, clipped to the frame; at most ~2 points per pixel column.
  dl->PushClipRect(a, b, true);
  for (const PlotSeries& s : series) {
    if (!s.x || !s.y) continue;
    const std::size_t n = std::min(s.x->size(), s.y->size());
    std::vector<ImVec2> pts;
    auto flush = [&] {
      if (pts.size() >= 2) {
        dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), s.color, 0, spec.line_width);
      }
      pts.clear();
    };
    render::walkPoints(
        s, b.x - a.x, [&](double xv, double yv) { pts.emplace_back(X(xv * spec.x_scale), Y(yv * spec.y_scale)); },
        flush);
    flush();
    if (spec.mark_last && n > 0 && std::isfinite((*s.y)[n - 1])) {
      dl->AddCircleFilled(ImVec2(X((*s.x)[n - 1] * spec.x_scale), Y((*s.y)[n - 1] * spec.y_scale)),
                          0.35f * fs, s.color);
    }
  }
  dl->PopClipRect();
  dl->AddRect(a, b, frame);

  // Legend: a short line of each series' colour before its name.
  for (std::size_t i = 0; i < series.size() && series.size() > 1; ++i) {
    if (series[i].label.empty()) continue;
    const ImVec2 at = legend_at[i];
    dl->AddLine(ImVec2(at.x, at.y + 0.45f * fs), ImVec2(at.x + 1.2f * fs, at.y + 0.45f * fs), series[i].color,
                std::max(3.0f, spec.line_width));
    dl->AddText(font, legend_fs, ImVec2(at.x + 1.6f * fs, at.y), text, series[i].label.c_str());
  }
  if (no_data) {
    const char* msg = "no data yet";
    const ImVec2 ts = ImGui::CalcTextSize(msg);
    dl->AddText(ImVec2(0.5f * (a.x + b.x - ts.x), 0.5f * (a.y + b.y - ts.y)), faint | IM_COL32(0, 0, 0, 255), msg);
  }
}

}  // namespace qs::app
