#include "app/headless/film_frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "render/camera.h"
#include "render/ticks.h"

namespace qs::app {

bool parseFrameLayout(const std::string& name, FrameLayout& layout) {
  if (name == "auto") layout = FrameLayout::kAuto;
  else if (name == "view") layout = FrameLayout::kView;
  else if (name == "plots") layout = FrameLayout::kPlots;
  else return false;
  return true;
}

bool usesFilmLayout(FrameLayout layout, int width) {
  return layout == FrameLayout::kPlots || (layout == FrameLayout::kAuto && width >= kFilmLayoutMinWidth);
}

FilmGeometry filmGeometry(int width, int height, const render::Font& font) {
  FilmGeometry g;
  const float W = static_cast<float>(width), H = static_cast<float>(height);
  // Text scales with the frame (sizes chosen at 1280 x 720), never below what still reads.
  const float s = std::min(H / 720.0f, W / 1280.0f);
  g.caption_px = std::max(11.0f, std::round(20.0f * s));
  g.text_px = std::max(10.0f, std::round(13.0f * s));
  g.title_px = std::max(10.0f, std::round(14.0f * s));
  const float m = std::max(4.0f, std::round(8.0f * s));
  const float lh = font.lineHeight(g.text_px);
  // Two caption lines across the top.
  g.caption = {m, std::round(0.5f * m), W - 2.0f * m, 2.0f * font.lineHeight(g.caption_px)};
  const float top = std::round(g.caption.bottom() + 0.5f * m);
  // Left 60 %: the view, its colour bar's column at its right, the scale bar under both.
  const float left = std::round(0.6f * W);
  const float bar_w = std::round(std::max(0.085f * W, 6.0f * g.text_px));
  const float band = std::round(2.0f * lh + m);
  g.view = {0.0f, top, left - bar_w, std::max(16.0f, H - top - band)};
  g.bar = {g.view.right(), top, bar_w, g.view.h};
  g.scale = {0.0f, g.view.bottom(), left, band};
  // Right 40 %: the plots, 2 x 2.
  const render::PixelRect area = {left + m, top, W - left - 2.0f * m, H - top - m};
  const float pw = std::floor(0.5f * (area.w - 2.0f * m)), ph = std::floor(0.5f * (area.h - m));
  for (int i = 0; i < 4; ++i) {
    g.plots[i] = {area.x + (i % 2) * (pw + 2.0f * m), area.y + (i / 2) * (ph + m), pw, ph};
  }
  return g;
}

namespace {

const char* procedureTitle(Procedure p) {
  switch (p) {
    case Procedure::kPacking: return "Packing";
    case Procedure::kCyclicTorsion: return "Cyclic torsion, undrained";
    case Procedure::kSandBoiling: return "Sand boiling";
    case Procedure::kSeepage: return "Upward seepage";
    case Procedure::kConsolidation: return "Oedometer consolidation";
  }
  return "";
}

// Joins the pieces of a caption: a no-break space before each separator, so that no line starts
// with one.
void addPiece(std::string& caption, const std::string& piece) {
  if (!caption.empty()) caption += "\u00a0\u00b7 ";
  caption += piece;
}

}  // namespace

std::string filmCaption(const Simulation& sim) {
  const Scenario& s = sim.scenario;
  const Controller& c = sim.control;
  const bool test = c.phase != Phase::kPacking;
  char buf[96];
  std::string caption = procedureTitle(s.procedure);
  std::snprintf(buf, sizeof buf, "t\u00a0=\u00a0%.3f\u00a0s", sim.history.rows.empty() ? 0.0 : sim.history.rows.back().time);
  addPiece(caption, buf);
  const bool loading = c.phase == Phase::kLoading || (c.phase == Phase::kDone && c.phase_before_done == Phase::kLoading);
  if (s.procedure == Procedure::kCyclicTorsion && loading) {
    std::snprintf(buf, sizeof buf, "cycle\u00a0%.1f\u00a0of\u00a0%d", c.shear_phase / (2.0 * std::numbers::pi), s.cycles);
    addPiece(caption, buf);
  }
  const bool has_ru = test && (s.procedure == Procedure::kCyclicTorsion || s.procedure == Procedure::kConsolidation);
  if (has_ru && c.sigma_v0 > 0.0 && !sim.history.rows.empty()) {
    std::snprintf(buf, sizeof buf, "r_u\u00a0=\u00a0%.2f", sim.history.rows.back().r_u);
    addPiece(caption, buf);
  }
  if (s.procedure == Procedure::kSandBoiling) {
    const int* cell = sim.live.injection_cell;
    std::snprintf(buf, sizeof buf, "injection\u00a0cell\u00a0(%d,%d,%d)", cell[0], cell[1], cell[2]);
    addPiece(caption, buf);
  }
  return caption + "\n" + phaseCaption(sim);
}

FilmFrame::FilmFrame(int width, int height, const std::string& font_path)
    : width_(width), height_(height), font_(font_path), geo_(filmGeometry(width, height, font_)) {}

void FilmFrame::editScene(render::Scene& scene) {
  overlay_.bar = scene.overlay.bar;
  overlay_.legend = scene.overlay.legend;
  overlay_.text_color = scene.overlay.text_color;
  scene.overlay.title.clear();
  scene.overlay.show_time = false;
  scene.overlay.bar.visible = false;
  scene.overlay.legend.clear();
  scene.overlay.strip.visible = false;
}

void FilmFrame::updateColumns(const Simulation& sim) {
  const std::vector<HistoryRow>& rows = sim.history.rows;
  const bool restarted = rows.size() < rows_taken_ || (rows_taken_ > 0 && rows.front().time != first_time_);
  if (panels_.empty() || restarted) {
    panels_ = plotPanels(sim.scenario, sim.history.probe_names);
    x_.assign(panels_.size(), {});
    y_.assign(panels_.size(), {});
    for (std::size_t p = 0; p < panels_.size(); ++p) y_[p].assign(panels_[p].curves.size(), {});
    rows_taken_ = 0;
  }
  if (!rows.empty()) first_time_ = rows.front().time;
  const bool packing = sim.scenario.procedure == Procedure::kPacking;
  for (; rows_taken_ < rows.size(); ++rows_taken_) {
    const HistoryRow& r = rows[rows_taken_];
    if (!packing && r.phase == static_cast<int>(Phase::kPacking)) continue;
    for (std::size_t p = 0; p < panels_.size(); ++p) {
      x_[p].push_back(panels_[p].x.value(r));
      for (std::size_t k = 0; k < panels_[p].curves.size(); ++k) y_[p][k].push_back(panels_[p].curves[k].y.value(r));
    }
  }
}

void FilmFrame::drawCaption(render::Canvas& c, const Simulation& sim) {
  const std::string text = filmCaption(sim);
  const std::size_t cut = text.find('\n');
  const std::string_view parts[2] = {std::string_view(text).substr(0, cut),
                                     cut == std::string::npos ? std::string_view() : std::string_view(text).substr(cut + 1)};
  // Each part wrapped on its own; the largest size up to the layout's at which they fit the
  // caption's two lines.
  std::vector<std::string> lines;
  float px = geo_.caption_px + 1.0f;
  do {
    px -= 1.0f;
    lines.clear();
    for (std::string_view part : parts) {
      for (std::string& line : render::wrapText(font_, part, px, geo_.caption.w)) lines.push_back(std::move(line));
    }
  } while (lines.size() > 2 && px > 9.0f);
  const float lh = font_.lineHeight(px);
  for (std::size_t i = 0; i < lines.size() && i < 2; ++i) {
    c.text(geo_.caption.x, geo_.caption.y + i * lh, lines[i], px, overlay_.text_color);
  }
}

namespace {

// The colour bar's display unit: Pa as kPa, m as mm, m/s as mm/s.
double displayScale(const std::string& unit, std::string& shown) {
  if (unit == "Pa") {
    shown = "kPa";
    return 1e-3;
  }
  if (unit == "m" || unit == "m/s") {
    shown = "m" + unit;
    return 1e3;
  }
  shown = unit;
  return 1.0;
}

const render::Color kFrameColor = {0.8f, 0.8f, 0.8f, 1.0f};

}  // namespace

void FilmFrame::drawColorBar(render::Canvas& c) {
  const render::PixelRect& r = geo_.bar;
  const float fs = geo_.text_px;
  const float lh = font_.lineHeight(fs);
  const float pad = std::round(0.6f * fs);
  const render::Color& text = overlay_.text_color;
  float y = r.y + pad;
  if (!overlay_.bar.visible) {
    // A categorical legend (element types): swatch and label per entry.
    for (const render::LegendEntry& e : overlay_.legend) {
      render::Color col = e.color;
      col.a = 1.0f;
      c.fillRect({r.x + pad, y + 0.2f * lh, 0.6f * lh, 0.6f * lh}, col);
      for (const std::string& line : render::wrapText(font_, e.label, fs, r.w - 2.0f * pad - lh)) {
        c.text(r.x + pad + lh, y, line, fs, text);
        y += lh;
      }
      y += 0.3f * lh;
    }
    return;
  }
  const render::ColorBar& bar = overlay_.bar;
  // The scene builder may have chosen the labels' unit already (a pressure in kPa).
  std::string unit = bar.unit;
  const double k = bar.label_scale != 1.0 ? bar.label_scale : displayScale(bar.unit, unit);
  for (const std::string& line : render::wrapText(font_, bar.name, fs, r.w - 2.0f * pad)) {
    c.text(r.x + pad, y, line, fs, text);
    y += lh;
  }
  if (!unit.empty() && unit != "-") {
    c.text(r.x + pad, y, "(" + unit + ")", fs, text);
    y += lh;
  }
  const float bw = std::round(1.1f * fs);
  const float tip = 0.9f * bw;
  const float x0 = r.x + pad, x1 = x0 + bw;
  const float y0 = std::round(y + 0.5f * lh + tip);
  const float y1 = std::round(r.bottom() - pad - 0.5f * lh - tip);
  if (y1 - y0 < 2.0f * lh) return;
  // One row of pixels per shade, the highest value at the top.
  for (float py = y0; py < y1; py += 1.0f) {
    const double f = (y1 - py - 0.5f) / (y1 - y0);
    c.fillRect({x0, py, bw, 1.0f}, render::mapColor(bar.scale.map, f));
  }
  c.strokeRect({x0 - 1.0f, y0 - 1.0f, bw + 2.0f, y1 - y0 + 2.0f}, 1.0f, kFrameColor);
  // Clipped ends: a triangle of the end colour beyond the bar, pointing away from it.
  if (bar.above) {
    c.triangle(x0 - 1.0f, y0 - 2.0f, x1 + 1.0f, y0 - 2.0f, 0.5f * (x0 + x1), y0 - 2.0f - tip, kFrameColor);
    c.triangle(x0 + 1.0f, y0 - 2.0f, x1 - 1.0f, y0 - 2.0f, 0.5f * (x0 + x1), y0 - tip + 1.0f,
               render::mapColor(bar.scale.map, 1.0));
  }
  if (bar.below) {
    c.triangle(x0 - 1.0f, y1 + 2.0f, x1 + 1.0f, y1 + 2.0f, 0.5f * (x0 + x1), y1 + 2.0f + tip, kFrameColor);
    c.triangle(x0 + 1.0f, y1 + 2.0f, x1 - 1.0f, y1 + 2.0f, 0.5f * (x0 + x1), y1 + tip - 1.0f,
               render::mapColor(bar.scale.map, 0.0));
  }
  // Nice ticks over the range, in the display unit.
  const double lo = bar.scale.lo * k, hi = bar.scale.hi * k;
  if (!(hi > lo)) return;
  const double step = render::niceStep(hi - lo, std::max(2, static_cast<int>((y1 - y0) / (2.5f * lh))));
  char buf[64];
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step) {
    const float ty = std::round(y1 - static_cast<float>((v - lo) / (hi - lo)) * (y1 - y0)) + 0.5f;
    c.line(x1 + 1.0f, ty, x1 + 0.4f * fs, ty, 1.0f, kFrameColor);
    render::formatTick(buf, sizeof buf, v, step);
    c.text(x1 + 0.6f * fs, ty - 0.5f * lh, buf, fs, text);
  }
}

void FilmFrame::drawScaleBar(render::Canvas& c, const render::Scene& scene, bool section) {
  const render::PixelRect& v = geo_.view;
  const int vw = static_cast<int>(v.w), vh = static_cast<int>(v.h);
  const render::Camera& cam = scene.camera;
  Eigen::Vector3f right, up, back;
  render::viewBasis(cam, right, up, back);
  // Pixels per metre at the camera's target (the framed box's centre: the section's plane).
  const float probe = 1e-3f;
  const Eigen::Vector3f a = render::projectToPixel(cam, cam.target, vw, vh);
  const Eigen::Vector3f b = render::projectToPixel(cam, cam.target + probe * right, vw, vh);
  const double ppm = std::abs(b.x() - a.x()) / probe;
  if (!(ppm > 0.0) || !std::isfinite(ppm)) return;
  const double length = render::niceStep(0.25 * vw / ppm, 1);  // m
  const float px = static_cast<float>(length * ppm);
  const float fs = geo_.text_px;
  const float lh = font_.lineHeight(fs);
  const float x0 = v.x + std::round(fs), y = std::round(geo_.scale.y + 0.5f * lh) + 0.5f;
  const render::Color& text = overlay_.text_color;
  c.line(x0, y, x0 + px, y, 2.0f, text);
  c.line(x0, y - 0.35f * lh, x0, y + 0.35f * lh, 2.0f, text);
  c.line(x0 + px, y - 0.35f * lh, x0 + px, y + 0.35f * lh, 2.0f, text);
  char buf[48];
  if (length >= 1e-3) std::snprintf(buf, sizeof buf, "%g\u00a0mm", length * 1e3);
  else std::snprintf(buf, sizeof buf, "%g\u00a0\u00b5m", length * 1e6);
  float x = x0 + px + 0.6f * fs;
  x += c.text(x, y - 0.5f * lh, buf, fs, text);
  if (section && !scene.arrows.empty()) {
    // The vectors' key: they are drawn to the view's scale (SceneOptions::vector_scale 1).
    x += 2.0f * fs;
    const render::Color& ac = scene.arrows.front().color;
    const float ax1 = x + 2.0f * fs;
    c.line(x, y, ax1, y, 2.0f, ac);
    c.triangle(ax1 + 0.5f * fs, y, ax1 - 0.2f * fs, y - 0.35f * fs, ax1 - 0.2f * fs, y + 0.35f * fs, ac);
    c.text(ax1 + 0.9f * fs, y - 0.5f * lh, "grain displacement since the test began, to scale", fs, text);
  }
}

void FilmFrame::drawInjectionCell(render::Canvas& c, const Simulation& sim, const render::Scene& scene,
                                  bool section) {
  if (sim.scenario.procedure != Procedure::kSandBoiling) return;
  const core::CellGrid& g = sim.model.fluid.grid;
  const int* cell = sim.live.injection_cell;
  const core::Vec3 lo = g.origin + core::Vec3(cell[0] - 1, cell[1] - 1, cell[2] - 1).cwiseProduct(g.width);
  const core::Vec3 hi = lo + g.width;
  const render::PixelRect& v = geo_.view;
  const int vw = static_cast<int>(v.w), vh = static_cast<int>(v.h);
  auto at = [&](double x, double y, double z) {
    const Eigen::Vector3f p = render::projectToPixel(scene.camera, Eigen::Vector3f(x, y, z), vw, vh);
    return Eigen::Vector2f(p.x() + v.x, p.y() + v.y);
  };
  // The edges: in the section the cell's cut by the slice plane, else its box.
  std::array<std::pair<Eigen::Vector2f, Eigen::Vector2f>, 12> edges;
  int n_edges = 0;
  if (section) {
    const double y = scene.cells.slice_position;
    const Eigen::Vector2f q[4] = {at(lo.x(), y, lo.z()), at(hi.x(), y, lo.z()), at(hi.x(), y, hi.z()), at(lo.x(), y, hi.z())};
    for (int i = 0; i < 4; ++i) edges[n_edges++] = {q[i], q[(i + 1) % 4]};
  } else {
    for (int axis = 0; axis < 3; ++axis) {
      for (int k = 0; k < 4; ++k) {
        core::Vec3 p = lo, e = lo;
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        p[a1] = e[a1] = (k & 1) ? hi[a1] : lo[a1];
        p[a2] = e[a2] = (k & 2) ? hi[a2] : lo[a2];
        e[axis] = hi[axis];
        edges[n_edges++] = {at(p.x(), p.y(), p.z()), at(e.x(), e.y(), e.z())};
      }
    }
  }
  c.setClip(v);
  const render::Color shadow = {0.0f, 0.0f, 0.0f, 0.7f}, white = {1.0f, 1.0f, 1.0f, 1.0f};
  float top = 1e9f, right = -1e9f;
  for (int i = 0; i < n_edges; ++i) c.line(edges[i].first.x(), edges[i].first.y(), edges[i].second.x(), edges[i].second.y(), 4.0f, shadow);
  for (int i = 0; i < n_edges; ++i) {
    const auto& [p, q] = edges[i];
    c.line(p.x(), p.y(), q.x(), q.y(), 2.0f, white);
    top = std::min({top, p.y(), q.y()});
    right = std::max({right, p.x(), q.x()});
  }
  const float fs = geo_.text_px;
  c.text(right + 0.4f * fs + 1.0f, top - 0.2f * fs + 1.0f, "injection", fs, shadow);
  c.text(right + 0.4f * fs, top - 0.2f * fs, "injection", fs, white);
  c.clearClip();
}

void FilmFrame::drawPlots(render::Canvas& c) {
  render::ChartStyle style;
  style.text_px = geo_.text_px;
  style.title_px = geo_.title_px;
  style.line_width = std::max(1.5f, std::round(geo_.text_px / 6.5f));
  style.text = overlay_.text_color;
  for (std::size_t p = 0; p < panels_.size() && p < 4; ++p) {
    const PlotPanel& panel = panels_[p];
    series_.resize(panel.curves.size());
    for (std::size_t k = 0; k < panel.curves.size(); ++k) {
      series_[k].label = panel.curves[k].label;
      series_[k].color = plotColor(panel.curves[k].color);
      series_[k].x = &x_[p];
      series_[k].y = &y_[p][k];
    }
    render::drawChart(c, geo_.plots[p], panel.spec, series_, style, points_);
  }
}

void FilmFrame::compose(const Simulation& sim, const render::Scene& scene, const render::Image& view, bool section,
                        render::Image& frame) {
  frame.width = width_;
  frame.height = height_;
  frame.rgb.resize(static_cast<std::size_t>(width_) * height_ * 3);
  render::Canvas c(frame, font_);
  c.fill(scene.background);
  // The rendered view into its place, row by row.
  const int vx = static_cast<int>(geo_.view.x), vy = static_cast<int>(geo_.view.y);
  const int w = std::min(view.width, width_ - vx), h = std::min(view.height, height_ - vy);
  for (int y = 0; y < h; ++y) {
    std::copy(view.pixel(0, y), view.pixel(0, y) + 3 * w, frame.rgb.data() + 3 * ((static_cast<std::size_t>(vy) + y) * width_ + vx));
  }
  updateColumns(sim);
  drawInjectionCell(c, sim, scene, section);
  drawCaption(c, sim);
  drawColorBar(c);
  drawScaleBar(c, scene, section);
  drawPlots(c);
}

}  // namespace qs::app
