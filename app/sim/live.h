// The parameters the window may change between steps, and their one table. Each row names a
// parameter as the scenario file does (its section and key; `_x`/`_y`/`_z` or `_j`/`_k`/`_l` for
// one component), its SI unit and accepted range, where its value comes from in the scenario,
// and how the window shows it. The edit queue, the edit log, the checkpoint and the window's
// widgets all walk this table, so a parameter is defined once.
#pragma once

#include <string>
#include <vector>

#include "app/sim/scenario.h"

namespace qs::app {

// The values, SI units. They start from the scenario's (liveFromScenario) and are applied by
// advanceSimulation before the next step (a change is logged in Simulation::log).
struct LiveParameters {
  double amplitude = 0.0;           // cyclic shear displacement amplitude, m
  double period = 1.0;              // cyclic period, s
  double confining_pressure = 0.0;  // P_c on the y sides, Pa
  double vertical_stress = 0.0;     // vertical stress applied by the loading plate, Pa
  double permeability[3] = {1.0e-4, 1.0e-4, 1.0e-4};  // K_x, K_y, K_z, m/s
  double bulk_modulus = 2.2e9;      // E_w, Pa
  double friction = 0.5;            // particle-particle Coulomb coefficient, -
  bool injection_on = true;         // sand boiling: the source in the injection cell flows
  int injection_cell[3] = {3, 3, 2};  // 1-based (j,k,l) of the injection cell
};

struct LiveParameter {
  enum class Widget { kSlider, kLogSlider, kSwitch, kCellIndex };
  const char* key;      // e.g. "cyclic.amplitude"
  const char* label;    // for the window and the edit log, e.g. "amplitude"
  const char* unit;     // SI unit of the value
  Widget widget;
  // Accepted values: within [lo, hi], above lo when lo_open; whole numbers for a cell index.
  double lo, hi;
  bool lo_open;
  bool cyclic_only, boiling_only;  // the procedures it means something in (neither: all)
  // The window shows value * display_scale in display_unit, on a slider from slider_lo(s) to
  // slider_hi(s) (in the displayed unit; s the scenario's value of this parameter).
  const char* display_unit;
  double display_scale;
  double (*slider_lo)(double s);
  double (*slider_hi)(double s);
  double (*get)(const LiveParameters& p);
  void (*set)(LiveParameters& p, double v);
  double (*from_scenario)(const Scenario& s);
};

const std::vector<LiveParameter>& liveParameters();
const LiveParameter* findLiveParameter(const std::string& key);

// The scenario's values (sand boiling: K_z raised by boiling.kz_factor).
LiveParameters liveFromScenario(const Scenario& s);
bool sameLive(const LiveParameters& a, const LiveParameters& b);
// "amplitude 2e-05 -> 4e-05 m; ..." for the parameters that differ.
std::string describeEdit(const LiveParameters& from, const LiveParameters& to);
// Sets the parameter `key` to `value` if the table accepts it; false for an unknown key or a
// value out of its range.
bool setLive(LiveParameters& p, const std::string& key, double value);

}  // namespace qs::app
