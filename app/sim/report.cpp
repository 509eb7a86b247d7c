#include "app/sim/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>

#include "app/sim/internal.h"

namespace qs::app {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using Rows = std::vector<HistoryRow>;

// The first row from time t0 on where `when` holds; nullptr if none.
const HistoryRow* firstRow(const Rows& rows, double t0, const std::function<bool(const HistoryRow&)>& when) {
  for (const HistoryRow& r : rows) {
    if (r.time >= t0 - 1e-12 && when(r)) return &r;
  }
  return nullptr;
}

// The largest of f over the rows in [t0, t1]; NaN if none.
double maxOver(const Rows& rows, double t0, double t1, const std::function<double(const HistoryRow&)>& f) {
  double m = kNaN;
  for (const HistoryRow& r : rows) {
    if (r.time < t0 - 1e-12 || r.time > t1 + 1e-12) continue;
    const double v = f(r);
    m = std::isnan(m) ? v : std::max(m, v);
  }
  return m;
}

// f at time t, linear between the rows around it; NaN outside them.
double at(const Rows& rows, double t, const std::function<double(const HistoryRow&)>& f) {
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].time < t) continue;
    const HistoryRow& a = rows[k - 1];
    const HistoryRow& b = rows[k];
    if (a.time > t) return kNaN;
    const double w = b.time > a.time ? (t - a.time) / (b.time - a.time) : 1.0;
    return (1.0 - w) * f(a) + w * f(b);
  }
  return kNaN;
}

// The step at which the test's first phase ends, as a time on the test clock, s.
double loadStart(const Scenario& s) {
  return static_cast<double>(stepsOf(firstPhaseTime(s), s.dt)) * s.dt;
}

void cyclicMetrics(const Simulation& sim, std::vector<Metric>& out) {
  const Scenario& s = sim.scenario;
  const Rows& rows = sim.history.rows;
  const double t0 = loadStart(s);
  const double period = s.period;
  const double t_end = rows.empty() ? t0 : rows.back().time;
  const HistoryRow* liq = firstRow(rows, t0, [&](const HistoryRow& r) { return r.r_u >= s.liquefied_r_u; });
  out.push_back({"N_L", "-", liq ? (liq->time - t0) / period : kNaN,
                 "cycles of loading until r_u first reached cyclic.liquefied_r_u (NaN: never)"});
  out.push_back({"peak_r_u", "-", maxOver(rows, t0, t_end, [](const HistoryRow& r) { return r.r_u; }),
                 "the largest r_u during the loading"});
  out.push_back({"e_change", "-", rows.empty() ? kNaN : rows.back().void_ratio - sim.control.void_ratio0,
                 "the specimen's void ratio at the end less that when loading began"});
  const auto tau = [](const HistoryRow& r) { return std::abs(r.shear_stress_base); };
  out.push_back({"tau_first_cycle", "Pa", maxOver(rows, t0, t0 + period, tau),
                 "the largest |shear stress at the base| in the first cycle"});
  out.push_back({"tau_last_cycle", "Pa", t_end - period >= t0 ? maxOver(rows, t_end - period, t_end, tau) : kNaN,
                 "the same in the last cycle"});
}

void seepageMetrics(const Simulation& sim, std::vector<Metric>& out) {
  const Scenario& s = sim.scenario;
  const Rows& rows = sim.history.rows;
  const double t0 = loadStart(s);
  const double ic = sim.control.critical_gradient;
  const auto ratio = [&](const HistoryRow& r) { return ic > 0.0 ? r.gradient / ic : kNaN; };
  const auto ratioAt = [&](const HistoryRow* r) { return r ? ratio(*r) : kNaN; };
  const HistoryRow* start = firstRow(rows, t0, [](const HistoryRow&) { return true; });
  const double h0 = start ? start->bed_height : 0.0;
  const double rb = s.radius_mean;
  out.push_back({"critical_gradient", "-", ic,
                 "i_c = (G_s - 1)/(1 + e), e of the bed over the grid's height when the test began"});
  out.push_back({"onset_ratio", "-",
                 ratioAt(firstRow(rows, t0, [](const HistoryRow& r) { return r.base_stress <= 0.01 * r.buoyant_weight; })),
                 "i/i_c when the grains' force on the base first fell below 1 % of their weight in water"});
  // The bed lifts as a piston fed through its base: its rise rate is the inflow the excess
  // gradient drives, k (i - i_c), so under a steady ramp the rise grows as (i - i_c)^2 and
  // sqrt(rise) is linear in i. The onset is that line's root, fitted over rises of 0.05 to 0.5
  // mean radii: clear of the bed's settling before it and of the boil after it, and free of
  // the lag that a rise threshold alone would add at a faster ramp.
  std::vector<double> fx, fy;
  for (const HistoryRow& r : rows) {
    const double rise = r.bed_height - h0;
    if (r.time < t0 - 1e-12 || rise < 0.05 * rb || rise > 0.5 * rb || !std::isfinite(ratio(r))) continue;
    fx.push_back(ratio(r));
    fy.push_back(std::sqrt(rise));
  }
  const LineFit fit = fitLine(fx, fy);
  out.push_back({"expansion_ratio", "-", fit.slope > 0.0 ? -fit.intercept / fit.slope : kNaN,
                 "i/i_c where the bed began to rise: sqrt(rise) against i/i_c (a parabola after onset) "
                 "fitted over rises of 0.05-0.5 mean radii and extrapolated to zero"});
  out.push_back({"expansion_rise_ratio", "-",
                 ratioAt(firstRow(rows, t0, [&](const HistoryRow& r) { return r.bed_height > h0 + 0.05 * rb; })),
                 "i/i_c when the bed's height first rose by 5 % of a mean radius (lags the onset by the ramp)"});
  out.push_back({"surface_lift_ratio", "-",
                 ratioAt(firstRow(rows, t0, [&](const HistoryRow& r) { return r.surface_lift > 0.5 * rb; })),
                 "i/i_c when a surface grain first rose by half a mean radius"});
  const double t_end = rows.empty() ? t0 : rows.back().time;
  const auto below = [&](const std::function<double(const HistoryRow&)>& f) {
    double m = kNaN;
    for (const HistoryRow& r : rows) {
      if (r.time < t0 - 1e-12 || r.time > t_end || !(ratio(r) < 0.9)) continue;
      m = std::isnan(m) ? f(r) : std::max(m, f(r));
    }
    return m;
  };
  out.push_back({"surface_lift_below_0.9", "m", below([](const HistoryRow& r) { return r.surface_lift; }),
                 "the largest rise of a surface grain while i < 0.9 i_c"});
  out.push_back({"max_lift_below_0.9", "m", below([](const HistoryRow& r) { return r.max_lift; }),
                 "the largest rise of any grain while i < 0.9 i_c"});
  // The balance holds for the bed at rest; while it rearranges (stick-slip as the effective
  // stress falls) the difference is the rate of change of the grains' momentum, which averages
  // out over a stretch of the ramp that begins and ends at rest. So it is judged over bins of
  // 0.1 i_c, each mean over its rows; the largest single row is reported beside it.
  constexpr double kBin = 0.1;
  std::vector<double> bin_sum(static_cast<std::size_t>(0.9 / kBin + 0.5), 0.0), bin_w(bin_sum.size(), 0.0);
  for (const HistoryRow& r : rows) {
    const double x = ratio(r);
    if (r.time < t0 - 1e-12 || !(x >= 0.0 && x < 0.9) || !(r.buoyant_weight > 0.0)) continue;
    const auto b = std::min(bin_sum.size() - 1, static_cast<std::size_t>(x / kBin));
    bin_sum[b] += r.base_stress + r.seepage_force - r.buoyant_weight;
    bin_w[b] += r.buoyant_weight;
  }
  double bin_error = kNaN;
  for (std::size_t b = 0; b < bin_sum.size(); ++b) {
    if (bin_w[b] > 0.0) bin_error = std::isnan(bin_error) ? std::abs(bin_sum[b]) / bin_w[b] : std::max(bin_error, std::abs(bin_sum[b]) / bin_w[b]);
  }
  out.push_back({"balance_error", "-", bin_error,
                 "the largest |base force + seepage force - buoyant weight| / buoyant weight, each a mean over 0.1 i_c of the ramp, while i < 0.9 i_c"});
  out.push_back({"balance_error_row", "-",
                 below([](const HistoryRow& r) {
                   return std::abs(r.base_stress + r.seepage_force - r.buoyant_weight) / r.buoyant_weight;
                 }),
                 "the same in a single output row (the bed's momentum changes carry it while it rearranges)"});
}

// The oedometer. The plate's settlement over H gives the specimen's mean strain, as the
// laboratory's dial gauge does; but the grains right under a rigid raft can compress more than
// the rest (the bedding of a rigid platen on loose grains: up to 3 times in the small demo
// specimens, within 10 % on average in the default ones), so the modulus that governs the
// layer is the gauge's, measured clear of the plate and the base (Controller::gauge), and c_v
// and T_v are taken from it.
void consolidationMetrics(const Simulation& sim, std::vector<Metric>& out) {
  const Scenario& s = sim.scenario;
  const Controller& c = sim.control;
  const Rows& rows = sim.history.rows;
  const double t0 = loadStart(s);
  const HistoryRow* start = firstRow(rows, t0, [](const HistoryRow&) { return true; });
  if (!start || rows.empty()) return;
  const HistoryRow& end = rows.back();
  const double height = c.plate_level;  // the soil below the plate, drained at its top
  const double ds = end.settlement - start->settlement;
  const double d_gauge = end.gauge_strain - start->gauge_strain;
  const double m_plate = ds > 0.0 ? s.load_stress * height / ds : kNaN;
  const double m_gauge = d_gauge > 0.0 ? s.load_stress / d_gauge : kNaN;
  const double gamma_w = s.water_density * kGravity;
  const double cv = s.permeability[2] * m_gauge / gamma_w;
  const auto tv_of = [&](double t) { return cv * (t - t0) / (height * height); };
  const auto u_p = [&](const HistoryRow& r) { return 1.0 - (r.u_mean - c.u0) / s.load_stress; };
  const auto u_s = [&](const HistoryRow& r) { return (r.settlement - start->settlement) / ds; };
  out.push_back({"drainage_height", "m", height, "H: the soil below the plate (base to plate level), drained at its top"});
  out.push_back({"settlement", "m", ds, "the plate's settlement under the step, at the end"});
  out.push_back({"modulus_plate", "Pa", m_plate, "constrained modulus from the plate's settlement: load_stress H / settlement"});
  out.push_back({"modulus", "Pa", m_gauge, "constrained modulus from the interior's strain (between 0.2 and 0.8 H, clear of the plate and the base): load_stress / strain"});
  out.push_back({"bedding", "-", m_gauge / m_plate,
                 "the plate's settlement over the gauge strain times H: the extra compression next to the plate and the base"});
  out.push_back({"c_v", "m^2/s", cv, "c_v = K_z M / gamma_w, M the gauge's modulus"});
  out.push_back({"T_v_end", "-", tv_of(end.time), "T_v = c_v t / H^2 at the end (the settlement is final from about 2)"});
  out.push_back({"initial_u_ratio", "-",
                 (maxOver(rows, t0, end.time, [](const HistoryRow& r) { return r.u_mean; }) - c.u0) / s.load_stress,
                 "the largest mean excess pressure after the step over the step (1: the water takes it all)"});
  for (double tv : {0.05, 0.2, 0.5}) {
    const double t = t0 + tv * height * height / cv;
    char name[32], theory[64];
    std::snprintf(name, sizeof name, "%.2g", tv);
    std::snprintf(theory, sizeof theory, " (Terzaghi: %.3f)", terzaghiU(tv));
    out.push_back({std::string("U_p_") + name, "-", at(rows, t, u_p),
                   "degree of consolidation from the mean excess pressure at T_v = " + std::string(name) + theory});
    out.push_back({std::string("U_s_") + name, "-", at(rows, t, u_s),
                   "degree of consolidation from the plate's settlement at T_v = " + std::string(name)});
  }
}

}  // namespace

LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit f;
  const std::size_t n = std::min(x.size(), y.size());
  if (n < 2) return f;
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += x[i];
    my += y[i];
  }
  mx /= static_cast<double>(n);
  my /= static_cast<double>(n);
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  if (!(sxx > 0.0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  return f;
}

double terzaghiU(double time_factor) {
  if (!(time_factor > 0.0)) return 0.0;
  double sum = 0.0;
  for (int m = 0; m < 200; ++m) {
    const double M = std::numbers::pi * (2 * m + 1) / 2.0;
    sum += 2.0 / (M * M) * std::exp(-M * M * time_factor);
  }
  return 1.0 - sum;
}

double seedRu(double cycle_ratio, double alpha) {
  if (cycle_ratio <= 0.0) return 0.0;
  if (cycle_ratio >= 1.0) return 1.0;
  return 0.5 + std::asin(2.0 * std::pow(cycle_ratio, 1.0 / alpha) - 1.0) / std::numbers::pi;
}

std::vector<Metric> runMetrics(const Simulation& sim) {
  std::vector<Metric> out;
  const Rows& rows = sim.history.rows;
  if (rows.empty()) return out;
  switch (sim.scenario.procedure) {
    case Procedure::kCyclicTorsion: cyclicMetrics(sim, out); break;
    case Procedure::kSeepage: seepageMetrics(sim, out); break;
    case Procedure::kConsolidation: consolidationMetrics(sim, out); break;
    case Procedure::kSandBoiling:
      out.push_back({"strip_rise", "m",
                     maxOver(rows, 0.0, rows.back().time, [](const HistoryRow& r) { return r.strip_dz_mean; }),
                     "the largest mean rise of the strip's elements"});
      break;
    case Procedure::kPacking: break;
  }
  const HistoryRow& last = rows.back();
  if (sim.scenario.procedure != Procedure::kPacking) {
    out.push_back({"load_start", "s", loadStart(sim.scenario),
                   "the time on the test clock when the loading began (after the rest or the seating)"});
  }
  out.push_back({"void_ratio_end", "-", last.void_ratio, "the specimen's void ratio at the end"});
  out.push_back({"coordination_end", "-", last.coordination, "contacts per element at the end"});
  return out;
}

std::string formatDuration(double s) {
  char buf[64];
  if (!std::isfinite(s) || s < 0) return "?";
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%d h %02d min", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%d min %02d s", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  } else {
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  }
  return buf;
}

}  // namespace qs::app
