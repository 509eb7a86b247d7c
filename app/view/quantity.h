// The quantities the view colours grains and cells by: one table that the window's menu and
// keys, the command line's --color-by and the headless frames all read, so a quantity has one
// name, label, unit, colour map and default range everywhere.
#pragma once

#include <string>
#include <vector>

#include "app/sim/scenario.h"
#include "app/sim/simulation.h"
#include "app/view/scene_builder.h"
#include "render/colormap.h"

namespace qs::app {

enum class Quantity : int {
  kPressure = 0,  // excess pore pressure of the element's cell, Pa
  kRu,            // r_u of the element's cell, -
  kVoidRatio,     // void ratio of the element's cell, -
  kEffectiveStress,  // vertical effective stress the element carries (its contacts), Pa
  kSpeed,         // |v|, m/s
  kDisplacement,  // |travel since the reference|, m
  kType,          // element type (categorical)
  kSingle,        // one colour
};

struct QuantityInfo {
  // How a test's colour range is chosen unless the user fixes one: from the data, or the scale
  // of the test (the pressure: +- the stress the water comes to carry, cyclic torsion's sigma_v,
  // the oedometer's step, the grains' weight in water on the base in seepage and sand boiling;
  // r_u: 0 to 1).
  // sigma'_v: 0 to the effective stress the skeleton carries before the test loads it.
  enum class Range { kAuto, kVerticalStress, kUnit, kEffectiveStress };
  Quantity quantity;
  const char* name;   // the command line's word, e.g. "pressure"
  const char* label;  // e.g. "excess pore pressure"
  const char* unit;   // SI, e.g. "Pa"
  ColorBy color_by;   // how the scene builder colours by it
  bool per_cell;      // a pore-water quantity of the element's cell (cell says which)
  bool per_grain;     // a Field per element from its contact forces (grainStressField)
  CellQuantity cell;
  render::ColorMap map;
  Range range;
};

const std::vector<QuantityInfo>& quantities();
const QuantityInfo& quantityInfo(Quantity q);
const QuantityInfo* findQuantity(const std::string& name);
// Every name, for messages: "pressure, ru, void_ratio, ...".
std::string quantityNames();
// A test's default colour range for the quantity in this scenario; false: from the data.
bool defaultRange(const QuantityInfo& q, const Scenario& s, double& lo, double& hi);
// The Field of a per-cell or per-grain quantity for the scene builder (empty for the others).
Field quantityField(const Simulation& sim, const QuantityInfo& q);

// The solid fraction of the specimen: the elements' volume over their bounding box (the
// domain's extent along a periodic axis); 0 when there are none. The box's faces add half a
// grain of void at each, a few per cent of a specimen ten grains across.
double specimenSolidFraction(const core::Model& model, const core::State& state);

// Every element's vertical effective stress sigma'_zz (Pa, compression positive) from its
// contacts (core::grainStress over its share of the specimen), as a per-particle Field. The
// share is the element's volume over the specimen's solid fraction: 1 / (1 + e) with the
// history's void ratio e when there is one (> 0), else specimenSolidFraction.
Field grainStressField(const core::Model& model, const core::State& state,
                       const std::vector<core::ContactForce>& contacts, double void_ratio = 0.0);

// The force a contact carries on average when the skeleton carries the quantity table's
// effective stress sigma'_ref of this scenario (N; 0 when it has none): from Love-Weber,
// sigma' = Z phi <F> / (4 pi r^2) for Z contacts per grain of radius r at solid fraction phi,
// taken with a loose packing's Z = 4.5 and phi = 0.6, so <F> = 4.65 r^2 sigma'_ref. The force
// network's widths count from it, so chains thin as the sand liquefies.
double referenceContactForce(const Scenario& s, const core::State& state);

}  // namespace qs::app
