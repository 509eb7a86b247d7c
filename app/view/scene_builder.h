// Turns the simulation state into the renderer's plain scene (render/scene.h): spheres coloured
// by the chosen quantity, the cell grid, walls, the periodic seam, displacement vectors in a
// strip (seed Fig. 11), the colour bar and the camera. The window, the headless frame recorder
// and the tests all build their scenes here, so every path shows the same picture.
//
// Quantities of the engine (element type, speed, displacement since a reference) come from the
// State; pore-water quantities (excess pore pressure, r_u, void ratio) come in as a Field the
// caller fills, per particle or per cell, so that render/ and this file need no change when the
// pore-water model grows.
#pragma once

#include <string>
#include <vector>

#include "core/model.h"
#include "core/stress.h"
#include "core/state.h"
#include "core/vec.h"
#include "render/camera.h"
#include "render/colormap.h"
#include "render/scene.h"

namespace qs::app {

enum class ColorBy {
  kSingle,        // one colour
  kType,          // element type, categorical colours with a legend
  kSpeed,         // |v|, m/s
  kDisplacement,  // |travel - travel_ref|, m
  kField,         // the caller's Field (pressure, r_u, void ratio, ...)
};

// The quantities by name, with their colour maps and ranges: view/quantity.h.

// A scalar quantity from outside the engine, per particle or per cell of a box grid.
struct Field {
  std::string name;                 // shown on the colour bar, e.g. "excess pore pressure"
  std::string unit;                 // e.g. "Pa", "-"
  std::vector<double> per_particle; // one per particle (takes precedence for the spheres), or empty
  // Cell grid: cell (i, j, k) spans origin + (i, j, k) * width .. + width, its value is
  // per_cell[i + n.x * (j + n.y * k)]. Spheres without per_particle values take the value of
  // the cell holding their centre.
  core::Vec3 origin = core::Vec3::Zero();  // m
  core::Vec3 width = core::Vec3::Ones();   // m
  core::Vec3i n = core::Vec3i::Zero();
  std::vector<double> per_cell;
};

// The pore-water quantities a Field can carry per cell.
enum class CellQuantity { kPressure, kRu, kVoidRatio };

// Every cell's excess pore pressure (Pa), r_u ((u - u0) / sigma_v0, the history's r_u basis
// (simulation.h); 0 while sigma_v0 <= 0) or void ratio
// as a Field, named for the colour bar. Empty (no per_cell values) when the model has no water or
// the state's fluid arrays do not match its grid.
Field cellField(const core::Model& model, const core::State& state, CellQuantity q, double sigma_v0,
                double u0 = 0.0);

struct SceneOptions {
  ColorBy color_by = ColorBy::kType;
  render::ColorMap map = render::ColorMap::kViridis;
  bool auto_range = true;           // range from the data; else [lo, hi]
  double lo = 0.0, hi = 1.0;
  render::Color single = {0.82f, 0.71f, 0.50f, 1.0f};
  std::vector<core::Vec3> travel_ref;  // per particle, the reference for kDisplacement (empty: 0)

  render::ViewPreset view = render::ViewPreset::kIso;

  // Cells of the Field's grid.
  render::CellView cell_view = render::CellView::kHidden;
  int slice_axis = 0;               // 0 x, 1 y, 2 z
  double slice_position = 0.0;      // m
  float cell_alpha = 0.35f;
  bool cell_outline = false;

  // Displacement vectors for the elements whose centres lie in [strip_lo, strip_hi]
  // (from travel_ref to now), projected on the plane normal to project_axis (-1: not
  // projected), drawn `vector_scale` times their length; those elements' radii are multiplied
  // by radius_factor and, with hide_outside_strip, the rest are not drawn.
  bool vectors = false;
  core::Vec3 strip_lo = core::Vec3::Zero(), strip_hi = core::Vec3::Zero();
  int project_axis = 0;
  double vector_scale = 1.0;
  double radius_factor = 0.3;
  bool hide_outside_strip = true;

  // The contact-force network: every touching pair of `contacts` as a band between the two
  // centres, its width and colour growing with the normal force up to a few times force_scale
  // (N; <= 0: the mean normal force of the contacts), the elements drawn at
  // network_radius_factor of their radius so that the bands show between them.
  bool force_network = false;
  double force_scale = 0.0;
  double network_radius_factor = 0.3;

  bool show_walls = true;           // active walls as faint translucent sheets
  bool show_box = true;             // the specimen box outline and the periodic seam
  std::string title;
  render::TimeStrip strip;          // optional time-history strip, copied into the overlay
};

// The box the default camera frames: the domain's x and y extent and, in z, from the domain's
// floor to the top of the highest particle (the domain's ceiling when there are none).
void specimenBox(const core::Model& model, const core::State& state, core::Vec3& lo,
                 core::Vec3& hi);

// A camera framing the box lo..hi for a view of the given aspect ratio (width / height), leaving
// the right side for the colour bar.
render::Camera boxCamera(const core::Vec3& lo, const core::Vec3& hi, render::ViewPreset view, float aspect);

// A camera on the specimen box for a view of the given aspect ratio (width / height).
render::Camera defaultCamera(const core::Model& model, const core::State& state,
                             render::ViewPreset view, float aspect);

// The per-particle scalar the options colour by (empty for kSingle and kType), with its name and
// unit. Reads state (and field for kField).
std::vector<float> particleScalar(const core::State& state, const SceneOptions& options,
                                  const Field* field, std::string* name, std::string* unit);

// The normal force of a contact (N, >= 0 under the no-tension law): the force on i along the
// branch from j, -f . d / |d|.
double normalForce(const core::ContactForce& c);

// Fills `scene` (everything but scene.camera, which the caller sets, e.g. from defaultCamera or
// a window's orbit). The colour range is resolved here (automatic or fixed) and written back in
// scene.spheres.scale and the colour bar. `contacts` (the touching pairs, core::touchingContacts)
// is read for the force network only.
void buildScene(const core::Model& model, const core::State& state, const SceneOptions& options,
                const Field* field, render::Scene& scene,
                const std::vector<core::ContactForce>* contacts = nullptr);

}  // namespace qs::app
