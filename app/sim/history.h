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
  // Seepage and the oedometer (0 in the other procedures):
  double gradient = 0.0;            // mean upward hydraulic gradient over the grid's height, -
  double critical_gradient = 0.0;   // i_c = (G_s - 1)/(1 + e) of the bed when the test began, -
  double base_stress = 0.0;         // the grains' normal force on the base / plan area, Pa
  double buoyant_weight = 0.0;      // the grains' weight in water / plan area, Pa
  double seepage_force = 0.0;       // the excess pressure's upward force on the grains / plan area, Pa
  double bed_height = 0.0;          // twice the grains' volume-weighted mean height, m
  double max_lift = 0.0;            // the largest upward displacement of a grain since the test began, m
  double surface_lift = 0.0;        // seepage: the same over the grains at the surface when it began, m
  double gauge_strain = 0.0;        // the oedometer: the interior's vertical strain since the test began (compression +), -
  std::vector<double> probe_u;      // excess pore pressure per probe cell, Pa
  std::vector<double> probe_e;      // void ratio per probe cell, -
};

// Every column of a row but the probes', in the CSV's order, as (name, member): the CSV writer
// and the checkpoint both walk it, so a new column is added here once.
template <class Row, class F>
void forEachColumn(Row& r, F&& f) {
  f("time", r.time);
  f("phase", r.phase);
  f("shear_displacement", r.shear_displacement);
  f("shear_stress_base", r.shear_stress_base);
  f("sigma_v_eff", r.sigma_v_eff);
  f("p_eff", r.p_eff);
  f("q", r.q);
  f("u_mean", r.u_mean);
  f("r_u", r.r_u);
  f("sigma_v_eff0", r.sigma_v_eff0);
  f("void_ratio", r.void_ratio);
  f("settlement", r.settlement);
  f("kinetic_energy", r.kinetic_energy);
  f("water_volume", r.water_volume);
  f("boundary_inflow", r.boundary_inflow);
  f("source_inflow", r.source_inflow);
  f("water_balance_error", r.water_balance_error);
  f("coordination", r.coordination);
  f("strip_dz_mean", r.strip_dz_mean);
  f("gradient", r.gradient);
  f("critical_gradient", r.critical_gradient);
  f("base_stress", r.base_stress);
  f("buoyant_weight", r.buoyant_weight);
  f("seepage_force", r.seepage_force);
  f("bed_height", r.bed_height);
  f("max_lift", r.max_lift);
  f("surface_lift", r.surface_lift);
  f("gauge_strain", r.gauge_strain);
}

struct History {
  std::vector<std::string> probe_names;  // "j_k_l" per probe cell (1-based)
  std::vector<HistoryRow> rows;
};

}  // namespace qs::app
