// Time histories: one row per output interval, fixed columns plus one excess-pressure and one
// void-ratio column per probe cell. Plain data; io/history_csv.h writes it as CSV.
#pragma once

#include <string>
#include <vector>

namespace qs::app {

struct HistoryRow {
  double time = 0.0;                // simulated time, s
  int phase = 0;                    // Phase of the simulation (simulation.h), -
  double shear_displacement = 0.0;  // prescribed x displacement of the loading plate, m
  double shear_stress_base = 0.0;   // x force of the specimen on the base plate / plate area, Pa
  double sigma_v_eff = 0.0;         // vertical effective stress from the contacts (Love-Weber), Pa
  double p_eff = 0.0;               // mean effective stress from the contacts, Pa
  double q = 0.0;                   // deviator sigma_v - (sigma_xx + sigma_yy)/2, Pa
  double u_mean = 0.0;              // mean excess pore pressure over the specimen cells, Pa
  double r_u = 0.0;                 // (u_mean - u0) / applied sigma'_v0 when loading began, -
  double sigma_v_eff0 = 0.0;        // the Love-Weber sigma'_v measured when loading began, Pa
  double void_ratio = 0.0;          // void ratio of the specimen, -
  double settlement = 0.0;          // the loading plate's downward travel since the test began, m
  double kinetic_energy = 0.0;      // J
  double water_volume = 0.0;        // total water in the grid, m^3
  double boundary_inflow = 0.0;     // water in through the faces since the test began, m^3
  double source_inflow = 0.0;       // water in from sources since the test began, m^3
  double water_balance_error = 0.0; // stored - initial - inflows, m^3 (round-off)
  double coordination = 0.0;        // mean contacts per element, -
  double strip_dz_mean = 0.0;       // sand boiling: mean vertical displacement of the strip, m
  std::vector<double> probe_u;      // excess pore pressure per probe cell, Pa
  std::vector<double> probe_e;      // void ratio per probe cell, -
};

struct History {
  std::vector<std::string> probe_names;  // "j_k_l" per probe cell (1-based)
  std::vector<HistoryRow> rows;
};

}  // namespace qs::app
