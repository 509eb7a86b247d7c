// The validation report's figures: the program decides what each shows (the series, already
// analysed), matplotlib draws them (assets/validation/plot.py, from a JSON manifest).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace qs::app {

struct Series {
  std::string kind = "line";  // line, points, errorbar, quiver
  std::string label;          // legend ("" for none)
  std::string style;          // matplotlib's format ("-", "--", "o", ...), "" for the kind's
  std::string color;          // "" for the cycle's
  std::vector<double> x, y;
  std::vector<double> err;    // errorbar: half-widths
  std::vector<double> u, v;   // quiver: the vectors
  double size = 3.0, width = 1.5, alpha = 1.0;
};

struct Panel {
  std::string title, xlabel, ylabel;
  std::string xscale;  // "" or "log"
  std::array<double, 2> xlim = {NAN, NAN}, ylim = {NAN, NAN};
  std::vector<Series> series;
};

struct Figure {
  std::string file;  // the PNG to write
  std::string title;
  std::vector<Panel> panels;
  int columns = 0;    // panels per row (0: all in one row)
  double width = 0.0, height = 0.0;  // inches (0: 6.4 x 4.2 per panel)
};

// Writes the manifest and runs `python3 script manifest`; throws std::runtime_error saying
// what to install when python3 or matplotlib is missing or the script fails.
void drawFigures(const std::vector<Figure>& figures, const std::string& manifest,
                 const std::string& script);

}  // namespace qs::app
