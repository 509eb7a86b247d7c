// The film layout of a headless frame: a caption across the top in plain language (what is
// happening, the time, the cycle and r_u), the 3-D view on the left with its colour bar in a
// column of its own and a scale bar under it, and the procedure's four time-history plots
// (app/view/plots.h) on the right, 2 x 2. Everything but the 3-D view is drawn on the CPU canvas
// (render/canvas.h) in TrueType, so the labels stay legible at any frame size.
//
// The frame recorder renders the view into a viewport of the layout's view size; editScene
// takes the overlay's colour bar (or type legend) out of the GL scene, and compose lays the
// frame out around the rendered view. Column buffers of the plots grow with the history and are
// reused between frames.
#pragma once

#include <string>
#include <vector>

#include "app/sim/simulation.h"
#include "app/view/plots.h"
#include "render/canvas.h"
#include "render/chart.h"
#include "render/scene.h"

namespace qs::app {

// Which frame --layout asks for: the film layout at 960 pixels wide or more (kAuto), the view
// alone, or the film layout at any size.
enum class FrameLayout { kAuto, kView, kPlots };
// "auto", "view", "plots". False if unknown.
bool parseFrameLayout(const std::string& name, FrameLayout& layout);
inline constexpr int kFilmLayoutMinWidth = 960;
bool usesFilmLayout(FrameLayout layout, int width);

// Where each part of a film frame goes, in pixels, and the text sizes.
struct FilmGeometry {
  render::PixelRect caption, view, bar, scale, plots[4];
  float caption_px = 20.0f;  // caption text
  float text_px = 13.0f;     // labels, ticks, legends
  float title_px = 14.0f;    // plot titles
};
FilmGeometry filmGeometry(int width, int height, const render::Font& font);

// The caption's text for the state: the procedure, the time, the cycle and r_u where they mean
// something, then a newline and phaseCaption (the caption's second line). Its numbers are
// joined to their names by no-break spaces, so a wrapped caption never splits one.
std::string filmCaption(const Simulation& sim);

class FilmFrame {
 public:
  // `font_path`: the TrueType font (the bitmap font when it cannot be read).
  FilmFrame(int width, int height, const std::string& font_path = render::kDefaultFontPath);

  const FilmGeometry& geometry() const { return geo_; }
  bool trueType() const { return font_.trueType(); }

  // Keeps the overlay's colour bar and legend for the canvas and empties the GL overlay.
  void editScene(render::Scene& scene);
  // Lays out `frame` (the film's size) around `view` (geometry().view's size): caption, view,
  // colour bar, scale bar, the injection cell's outline (sand boiling), the plots.
  void compose(const Simulation& sim, const render::Scene& scene, const render::Image& view, bool section,
               render::Image& frame);

 private:
  void updateColumns(const Simulation& sim);
  void drawCaption(render::Canvas& c, const Simulation& sim);
  void drawColorBar(render::Canvas& c);
  void drawScaleBar(render::Canvas& c, const render::Scene& scene, bool section);
  void drawInjectionCell(render::Canvas& c, const Simulation& sim, const render::Scene& scene, bool section);
  void drawPlots(render::Canvas& c);

  int width_, height_;
  render::Font font_;
  FilmGeometry geo_;
  render::Overlay overlay_;  // the scene's overlay as built (bar, legend)
  std::vector<PlotPanel> panels_;
  // Per panel its x values, per curve its y values, from the history rows taken so far.
  std::vector<std::vector<double>> x_;
  std::vector<std::vector<std::vector<double>>> y_;
  std::vector<render::ChartSeries> series_;
  std::vector<float> points_;
  std::size_t rows_taken_ = 0;
  double first_time_ = 0.0;  // the first row taken's time, to notice a restarted history
};

}  // namespace qs::app
