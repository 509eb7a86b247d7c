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
  enum class Range { kAuto, kVerticalStress, kUnit };
  Quantity quantity;
  const char* name;   // the command line's word, e.g. "pressure"
  const char* label;  // e.g. "excess pore pressure"
  const char* unit;   // SI, e.g. "Pa"
  ColorBy color_by;   // how the scene builder colours by it
  bool per_cell;      // a pore-water quantity of the element's cell (cell says which)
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
// The Field of a per-cell quantity for the scene builder (empty for the others).
Field quantityField(const Simulation& sim, const QuantityInfo& q);

}  // namespace qs::app
