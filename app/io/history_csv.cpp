#include "app/history.h"

#include <cstdio>

namespace qs::app {

std::string historyHeader(const History& h) {
  std::string s =
      "time,phase,shear_displacement,shear_stress_base,sigma_v_eff,p_eff,q,u_mean,r_u,"
      "sigma_v_eff0,void_ratio,settlement,kinetic_energy,water_volume,boundary_inflow,"
      "source_inflow,water_balance_error,coordination,strip_dz_mean";
  for (const std::string& n : h.probe_names) s += ",u_" + n;
  for (const std::string& n : h.probe_names) s += ",e_" + n;
  return s;
}

std::string historyLine(const HistoryRow& r) {
  std::string s;
  char buf[40];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.10g", v);
    if (!s.empty()) s += ',';
    s += buf;
  };
  put(r.time);
  s += "," + std::to_string(r.phase);
  for (double v : {r.shear_displacement, r.shear_stress_base, r.sigma_v_eff, r.p_eff, r.q, r.u_mean, r.r_u,
                   r.sigma_v_eff0, r.void_ratio, r.settlement, r.kinetic_energy, r.water_volume,
                   r.boundary_inflow, r.source_inflow, r.water_balance_error, r.coordination,
                   r.strip_dz_mean}) {
    put(v);
  }
  for (double v : r.probe_u) put(v);
  for (double v : r.probe_e) put(v);
  return s;
}

}  // namespace qs::app
