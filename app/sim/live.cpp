#include "app/sim/live.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace qs::app {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using W = LiveParameter::Widget;

double zero(double) { return 0.0; }

}  // namespace

const std::vector<LiveParameter>& liveParameters() {
  // clang-format off
  static const std::vector<LiveParameter> rows = {
      {"cyclic.amplitude", "amplitude", "m", W::kSlider, 0.0, 1.0, false, true, false, "mm", 1e3,
       zero, [](double s) { return std::max(1.0, 5.0 * s * 1e3); },
       [](const LiveParameters& p) { return p.amplitude; },
       [](LiveParameters& p, double v) { p.amplitude = v; },
       [](const Scenario& s) { return s.amplitude; }},
      {"cyclic.period", "period", "s", W::kSlider, 0.0, 1e6, true, true, false, "s", 1.0,
       [](double s) { return 0.2 * s; }, [](double s) { return 5.0 * s; },
       [](const LiveParameters& p) { return p.period; },
       [](LiveParameters& p, double v) { p.period = v; },
       [](const Scenario& s) { return s.period; }},
      {"cyclic.confining_pressure", "cell pressure P_c", "Pa", W::kSlider, 0.0, 1e9, false, true,
       false, "kPa", 1e-3, zero, [](double s) { return std::max(10.0, 4.0 * s * 1e-3); },
       [](const LiveParameters& p) { return p.confining_pressure; },
       [](LiveParameters& p, double v) { p.confining_pressure = v; },
       [](const Scenario& s) { return s.confining_pressure; }},
      {"cyclic.vertical_stress", "vertical stress", "Pa", W::kSlider, 0.0, 1e9, false, true, false,
       "kPa", 1e-3, zero, [](double s) { return std::max(10.0, 4.0 * s * 1e-3); },
       [](const LiveParameters& p) { return p.vertical_stress; },
       [](LiveParameters& p, double v) { p.vertical_stress = v; },
       [](const Scenario& s) { return s.vertical_stress; }},
      {"water.permeability_x", "K_x", "m/s", W::kLogSlider, 0.0, 1e3, true, false, false, "m/s", 1.0,
       [](double) { return 1e-7; }, [](double) { return 1.0; },
       [](const LiveParameters& p) { return p.permeability[0]; },
       [](LiveParameters& p, double v) { p.permeability[0] = v; },
       [](const Scenario& s) { return s.permeability[0]; }},
      {"water.permeability_y", "K_y", "m/s", W::kLogSlider, 0.0, 1e3, true, false, false, "m/s", 1.0,
       [](double) { return 1e-7; }, [](double) { return 1.0; },
       [](const LiveParameters& p) { return p.permeability[1]; },
       [](LiveParameters& p, double v) { p.permeability[1] = v; },
       [](const Scenario& s) { return s.permeability[1]; }},
      {"water.permeability_z", "K_z", "m/s", W::kLogSlider, 0.0, 1e3, true, false, false, "m/s", 1.0,
       [](double) { return 1e-7; }, [](double) { return 1.0; },
       [](const LiveParameters& p) { return p.permeability[2]; },
       [](LiveParameters& p, double v) { p.permeability[2] = v; },
       [](const Scenario& s) {
         return s.procedure == Procedure::kSandBoiling ? s.permeability[2] * s.kz_factor
                                                        : s.permeability[2];
       }},
      {"water.bulk_modulus", "water E_w", "Pa", W::kLogSlider, 0.0, 1e12, true, false, false, "MPa",
       1e-6, [](double) { return 0.1; }, [](double) { return 3000.0; },
       [](const LiveParameters& p) { return p.bulk_modulus; },
       [](LiveParameters& p, double v) { p.bulk_modulus = v; },
       [](const Scenario& s) { return s.bulk_modulus; }},
      {"contact.friction", "friction", "-", W::kSlider, 0.0, 10.0, false, false, false, "-", 1.0,
       zero, [](double) { return 1.5; },
       [](const LiveParameters& p) { return p.friction; },
       [](LiveParameters& p, double v) { p.friction = v; },
       [](const Scenario& s) { return s.friction; }},
      {"boiling.injection_on", "water injection", "-", W::kSwitch, 0.0, 1.0, false, false, true, "-",
       1.0, zero, [](double) { return 1.0; },
       [](const LiveParameters& p) { return p.injection_on ? 1.0 : 0.0; },
       [](LiveParameters& p, double v) { p.injection_on = v != 0.0; },
       [](const Scenario&) { return 1.0; }},
      {"boiling.injection_j", "injection cell j", "-", W::kCellIndex, 1.0, 200.0, false, false, true,
       "-", 1.0, [](double) { return 1.0; }, [](double) { return 200.0; },
       [](const LiveParameters& p) { return static_cast<double>(p.injection_cell[0]); },
       [](LiveParameters& p, double v) { p.injection_cell[0] = static_cast<int>(v); },
       [](const Scenario& s) { return static_cast<double>(s.injection.j); }},
      {"boiling.injection_k", "injection cell k", "-", W::kCellIndex, 1.0, 200.0, false, false, true,
       "-", 1.0, [](double) { return 1.0; }, [](double) { return 200.0; },
       [](const LiveParameters& p) { return static_cast<double>(p.injection_cell[1]); },
       [](LiveParameters& p, double v) { p.injection_cell[1] = static_cast<int>(v); },
       [](const Scenario& s) { return static_cast<double>(s.injection.k); }},
      {"boiling.injection_l", "injection cell l", "-", W::kCellIndex, 1.0, 200.0, false, false, true,
       "-", 1.0, [](double) { return 1.0; }, [](double) { return 200.0; },
       [](const LiveParameters& p) { return static_cast<double>(p.injection_cell[2]); },
       [](LiveParameters& p, double v) { p.injection_cell[2] = static_cast<int>(v); },
       [](const Scenario& s) { return static_cast<double>(s.injection.l); }},
  };
  // clang-format on
  return rows;
}

const LiveParameter* findLiveParameter(const std::string& key) {
  for (const LiveParameter& row : liveParameters()) {
    if (key == row.key) return &row;
  }
  return nullptr;
}

LiveParameters liveFromScenario(const Scenario& s) {
  LiveParameters p;
  for (const LiveParameter& row : liveParameters()) row.set(p, row.from_scenario(s));
  return p;
}

bool sameLive(const LiveParameters& a, const LiveParameters& b) {
  for (const LiveParameter& row : liveParameters()) {
    if (row.get(a) != row.get(b)) return false;
  }
  return true;
}

std::string describeEdit(const LiveParameters& from, const LiveParameters& to) {
  std::ostringstream o;
  for (const LiveParameter& row : liveParameters()) {
    const double a = row.get(from), b = row.get(to);
    if (a == b) continue;
    o << row.label << " " << a << " -> " << b;
    if (std::string(row.unit) != "-") o << " " << row.unit;
    o << "; ";
  }
  return o.str();
}

bool setLive(LiveParameters& p, const std::string& key, double value) {
  const LiveParameter* row = findLiveParameter(key);
  if (!row || !std::isfinite(value)) return false;
  if (row->lo_open ? !(value > row->lo) : !(value >= row->lo)) return false;
  if (!(value <= row->hi)) return false;
  if (row->widget == W::kCellIndex && value != std::floor(value)) return false;
  row->set(p, value);
  return true;
}

}  // namespace qs::app
