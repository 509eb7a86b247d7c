#include "app/gui/history.h"

#include <cstdio>
#include <limits>

namespace qs::app {

static void halve(std::vector<double>& v) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < v.size(); i += 2) v[k++] = v[i];
  v.resize(k);
}

static std::string cellName(const Cell& c) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%d,%d,%d)", c.j, c.k, c.l);
  return buf;
}

void appendSample(GuiHistory& h, const Snapshot& s) {
  std::vector<std::string> names;
  for (const ProbeSample& p : s.probes) names.push_back(cellName(p.cell));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // A new simulation, or its clock gone back: the test has begun from the specimen the window
  // packed, on a clock of its own from zero (as history.csv's), and is plotted from its start
  // (dropping its samples until its clock passed the packing's end would show the packing and
  // then only the test's late part).
  if (s.generation != h.generation || (!h.time.empty() && s.row.time < h.time.back())) {
    h = GuiHistory{};
    h.generation = s.generation;
  }
  if (names != h.probe_names) {
    // A probe added (a picked cell) starts with gaps; one kept keeps its past.
    std::vector<std::vector<double>> u(names.size()), e(names.size());
    for (std::size_t i = 0; i < names.size(); ++i) {
      bool found = false;
      for (std::size_t k = 0; k < h.probe_names.size(); ++k) {
        if (h.probe_names[k] == names[i]) {
          u[i] = std::move(h.probe_u[k]);
          e[i] = std::move(h.probe_e[k]);
          found = true;
          break;
        }
      }
      if (!found) {
        u[i].assign(h.time.size(), nan);
        e[i].assign(h.time.size(), nan);
      }
    }
    h.probe_names = names;
    h.probe_u = std::move(u);
    h.probe_e = std::move(e);
  }
  const HistoryRow& r = s.row;
  if (!h.time.empty() && r.time <= h.time.back()) return;
  if (h.time.size() >= kGuiHistoryCapacity) {
    for (auto* v : {&h.time, &h.shear_displacement, &h.shear_stress_base, &h.p_eff,
                    &h.sigma_v_eff, &h.u_mean, &h.r_u, &h.void_ratio}) {
      halve(*v);
    }
    for (auto& v : h.probe_u) halve(v);
    for (auto& v : h.probe_e) halve(v);
  }
  h.time.push_back(r.time);
  h.shear_displacement.push_back(r.shear_displacement);
  h.shear_stress_base.push_back(r.shear_stress_base);
  h.p_eff.push_back(r.p_eff);
  h.sigma_v_eff.push_back(r.sigma_v_eff);
  h.u_mean.push_back(r.u_mean);
  h.r_u.push_back(r.r_u);
  h.void_ratio.push_back(r.void_ratio);
  for (std::size_t i = 0; i < s.probes.size(); ++i) {
    h.probe_u[i].push_back(s.probes[i].valid ? s.probes[i].u : nan);
    h.probe_e[i].push_back(s.probes[i].valid ? s.probes[i].e : nan);
  }
}

}  // namespace qs::app
