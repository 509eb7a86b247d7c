#include "app/view/plots.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

namespace qs::app {

double HistorySource::value(const HistoryRow& row) const {
  if (column) return row.*column;
  const std::vector<double>& v = probe_void_ratio ? row.probe_e : row.probe_u;
  if (probe < 0 || probe >= static_cast<int>(v.size())) return std::numeric_limits<double>::quiet_NaN();
  return v[probe];
}

render::Color plotColor(int index) {
  static const render::Color kColors[] = {
      {0.92f, 0.92f, 0.92f, 1.0f}, {0.35f, 0.71f, 1.0f, 1.0f}, {1.0f, 0.59f, 0.24f, 1.0f},
      {0.47f, 0.86f, 0.43f, 1.0f}, {0.94f, 0.35f, 0.78f, 1.0f}, {1.0f, 0.9f, 0.31f, 1.0f}};
  const int n = static_cast<int>(sizeof kColors / sizeof kColors[0]);
  return kColors[((index % n) + n) % n];
}

namespace {

HistorySource column(double HistoryRow::*c) {
  HistorySource s;
  s.column = c;
  return s;
}

HistorySource probe(int i, bool void_ratio) {
  HistorySource s;
  s.column = nullptr;
  s.probe = i;
  s.probe_void_ratio = void_ratio;
  return s;
}

// How a panel's y axis meets zero: a line at 0 inside the range, or the range starting at 0.
enum class Zero { kNone, kLine, kInRange };

PlotPanel timePanel(const std::string& title, const std::string& y_label, double y_scale, Zero zero,
                    std::vector<PanelCurve> curves) {
  PlotPanel p;
  p.spec.title = title;
  p.spec.x_label = "t (s)";
  p.spec.y_label = y_label;
  p.spec.y_scale = y_scale;
  p.spec.zero_line = zero == Zero::kLine;
  p.spec.y_from_zero = zero == Zero::kInRange;
  p.curves = std::move(curves);
  return p;
}

// "(3,3,2)" from the history's "3_3_2", with ", injection" for the injection cell.
std::string probeLabel(const std::string& name, const Scenario& s) {
  int j = 0, k = 0, l = 0;
  if (std::sscanf(name.c_str(), "%d_%d_%d", &j, &k, &l) != 3) return name;
  std::string label = "(" + std::to_string(j) + "," + std::to_string(k) + "," + std::to_string(l) + ")";
  if (s.procedure == Procedure::kSandBoiling && j == s.injection.j && k == s.injection.k && l == s.injection.l) {
    label += " injection";
  }
  return label;
}

// The probe cells' curves, colours from 1 (0 is the specimen's mean).
void addProbes(PlotPanel& p, const Scenario& s, const std::vector<std::string>& names, bool void_ratio) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    p.curves.push_back({probeLabel(names[i], s), probe(static_cast<int>(i), void_ratio), static_cast<int>(i) + 1});
  }
}

}  // namespace

std::vector<PlotPanel> plotPanels(const Scenario& s, const std::vector<std::string>& probes) {
  using R = HistoryRow;
  std::vector<PlotPanel> out;
  switch (s.procedure) {
    case Procedure::kCyclicTorsion: {
      out.push_back(timePanel("(a) shear displacement", "\u03b4 (mm)", 1e3, Zero::kLine,
                              {{"loading plate", column(&R::shear_displacement), 1}}));
      out.push_back(timePanel("(b) base shear stress", "\u03c4 (kPa)", 1e-3, Zero::kLine,
                              {{"base plate", column(&R::shear_stress_base), 2}}));
      out.push_back(timePanel("(c) excess pore pressure", "u (kPa)", 1e-3, Zero::kLine, {{"mean", column(&R::u_mean), 0}}));
      addProbes(out.back(), s, probes, false);
      PlotPanel d = timePanel("(d) stress path", "\u03c4 (kPa)", 1e-3, Zero::kLine, {{"", column(&R::shear_stress_base), 3}});
      d.spec.x_label = "p\u2032 (kPa)";
      d.x = column(&R::p_eff);
      d.spec.x_scale = 1e-3;
      d.spec.x_from_zero = true;
      d.spec.x_is_time = false;
      out.push_back(d);
      break;
    }
    case Procedure::kSandBoiling:
      out.push_back(timePanel("(a) excess pore pressure", "u (kPa)", 1e-3, Zero::kLine, {}));
      addProbes(out.back(), s, probes, false);
      out.push_back(timePanel("(b) void ratio", "e (-)", 1.0, Zero::kNone, {}));
      addProbes(out.back(), s, probes, true);
      out.push_back(timePanel("(c) rise of the grains", "\u0394z (mm)", 1e3, Zero::kLine,
                              {{"strip mean", column(&R::strip_dz_mean), 0}, {"highest", column(&R::max_lift), 2}}));
      out.push_back(timePanel("(d) water injected", "V (cm\u00b3)", 1e6, Zero::kInRange,
                              {{"", column(&R::source_inflow), 1}}));
      break;
    case Procedure::kSeepage:
      out.push_back(timePanel("(a) hydraulic gradient", "i (-)", 1.0, Zero::kInRange,
                              {{"mean", column(&R::gradient), 0}, {"critical", column(&R::critical_gradient), 2}}));
      out.push_back(timePanel("(b) stresses on the grains", "(kPa)", 1e-3, Zero::kInRange,
                              {{"on the base", column(&R::base_stress), 1},
                               {"weight in water", column(&R::buoyant_weight), 0},
                               {"seepage", column(&R::seepage_force), 2}}));
      out.push_back(timePanel("(c) lift", "\u0394z (mm)", 1e3, Zero::kLine,
                              {{"surface", column(&R::surface_lift), 1}, {"highest", column(&R::max_lift), 2}}));
      out.push_back(timePanel("(d) excess pore pressure", "u (kPa)", 1e-3, Zero::kNone, {}));
      addProbes(out.back(), s, probes, false);
      break;
    case Procedure::kConsolidation:
      out.push_back(timePanel("(a) settlement", "s (mm)", 1e3, Zero::kInRange,
                              {{"loading plate", column(&R::settlement), 1}}));
      out.push_back(timePanel("(b) excess pore pressure", "u (kPa)", 1e-3, Zero::kLine, {{"mean", column(&R::u_mean), 0}}));
      addProbes(out.back(), s, probes, false);
      out.push_back(timePanel("(c) vertical strain", "\u03b5 (%)", 1e2, Zero::kInRange, {{"gauge", column(&R::gauge_strain), 2}}));
      out.push_back(timePanel("(d) void ratio", "e (-)", 1.0, Zero::kNone, {{"specimen", column(&R::void_ratio), 0}}));
      break;
    case Procedure::kPacking:
      out.push_back(timePanel("(a) kinetic energy", "E (\u00b5J)", 1e6, Zero::kInRange, {{"", column(&R::kinetic_energy), 2}}));
      out.push_back(timePanel("(b) void ratio", "e (-)", 1.0, Zero::kNone, {{"specimen", column(&R::void_ratio), 0}}));
      out.push_back(timePanel("(c) excess pore pressure", "u (kPa)", 1e-3, Zero::kLine, {{"mean", column(&R::u_mean), 0}}));
      addProbes(out.back(), s, probes, false);
      out.push_back(timePanel("(d) coordination number", "Z (-)", 1.0, Zero::kInRange, {{"", column(&R::coordination), 3}}));
      break;
  }
  return out;
}

}  // namespace qs::app
