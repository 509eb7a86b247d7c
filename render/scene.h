// The plain scene: everything the renderer draws, as lists of shapes with their colours or
// scalars, a camera and an overlay. Built from the simulation state by app/scene_builder (or by
// hand in tests and benchmarks); the renderer reads nothing else. Lengths in m, floats because
// that is what the GPU takes.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/colormap.h"

namespace qs::render {

// How a set of shapes gets its colours.
enum class ColorMode {
  kSingle,  // one colour for all (`single`)
  kScalar,  // per-item scalar through `scale`
  kRgb,     // per-item colour (`rgb`)
};

struct SphereSet {
  std::vector<Eigen::Vector3f> centre;  // m
  std::vector<float> radius;            // m (already reduced where a view asks for it)
  ColorMode mode = ColorMode::kSingle;
  std::vector<float> scalar;            // per sphere, for kScalar
  std::vector<Color> rgb;               // per sphere, for kRgb
  Color single = {0.82f, 0.71f, 0.50f, 1.0f};
  ColorScale scale;                     // for kScalar

  std::size_t size() const { return centre.size(); }
};

// A box grid of cells; cell (i, j, k) spans origin + (i, j, k) * width .. + width; its scalar is
// value[i + n.x * (j + n.y * k)].
enum class CellView {
  kHidden,  // nothing (the outline may still be drawn)
  kBoxes,   // every cell as a translucent box
  kSlice,   // the cells cut by a plane normal to `slice_axis` at `slice_position`, as a quad sheet
};
struct CellGrid {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();  // m
  Eigen::Vector3f width = Eigen::Vector3f::Ones();   // m per cell
  Eigen::Vector3i n = Eigen::Vector3i::Zero();       // cells per axis
  std::vector<float> value;                          // n.prod() scalars (may be empty)
  ColorScale scale;
  CellView view = CellView::kHidden;
  int slice_axis = 0;             // 0 x, 1 y, 2 z
  float slice_position = 0.0f;    // m along slice_axis
  float alpha = 0.35f;            // opacity of boxes / slice
  bool outline = false;           // grid lines (cell edges on the box's faces)
  Color outline_color = {0.7f, 0.7f, 0.7f, 0.35f};

  std::size_t count() const { return static_cast<std::size_t>(n.x()) * n.y() * n.z(); }
};

// Line segments (grid outlines, box edges, the periodic seam).
struct Segment {
  Eigen::Vector3f a, b;
  Color color;
};

// Flat translucent quads (walls), corners in order around the quad.
struct Quad {
  Eigen::Vector3f corner[4];
  Color color;
};

// Displacement vectors: from `from` (reference position) to `to` (current position).
struct Arrow {
  Eigen::Vector3f from, to;
  Color color;
};

// A flat band from a to b, half_width (m) either side of the segment, turned to face the eye: the
// contact-force network, one band per touching pair, its width and colour growing with the force.
struct Ribbon {
  Eigen::Vector3f a, b;
  float half_width;
  Color color;
};

struct ColorBar {
  bool visible = false;
  std::string name;  // quantity, e.g. "excess pore pressure"
  std::string unit;  // of the labels, e.g. "kPa"
  ColorScale scale;  // in the quantity's SI unit
  double label_scale = 1.0;  // the labels read scale values times this (Pa -> kPa: 1e-3)
  // Some values shown lie below scale.lo / above scale.hi: the bar then ends in a triangle of
  // the end colour, as a plotted colour bar marks a clipped range ("extend" in matplotlib).
  bool below = false;
  bool above = false;
};

struct LegendEntry {  // categorical legend (element types)
  std::string label;
  Color color;
};

// A small time-history plot in a corner: value against t, with a marker at t_now.
struct TimeStrip {
  bool visible = false;
  std::string label;
  std::string unit;
  std::vector<float> t;      // s
  std::vector<float> value;
  float t_now = 0.0f;
};

struct Overlay {
  std::string title;           // top left, first line
  bool show_time = true;
  double time = 0.0;           // s, written "t = ... s" under the title
  ColorBar bar;
  std::vector<LegendEntry> legend;
  TimeStrip strip;
  Color text_color = {0.93f, 0.93f, 0.93f, 1.0f};
  int text_scale = 0;          // pixel size of a font pixel; 0 = from the view height
};

struct Scene {
  Color background = {0.11f, 0.12f, 0.14f, 1.0f};
  Camera camera;
  SphereSet spheres;
  CellGrid cells;
  std::vector<Segment> segments;
  std::vector<Quad> quads;
  std::vector<Arrow> arrows;
  std::vector<Ribbon> ribbons;
  Overlay overlay;
};

}  // namespace qs::render
