// Set-up and measures of the pore water: grid construction, boundary pressure histories,
// initialisation, porosity, void ratio and the water balance.
#include "core/pore_water.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace qs::core {

CellGrid coveringGrid(const Domain& domain, double width, double z_top) {
  if (!(width > 0.0)) throw std::invalid_argument("cell width must be positive");
  CellGrid g;
  g.origin = domain.lo;
  g.periodic = domain.periodic;
  for (int a = 0; a < 2; ++a) {
    const double l = domain.hi[a] - domain.lo[a];
    g.n[a] = std::max(1, static_cast<int>(std::lround(l / width)));
    g.width[a] = l / g.n[a];
  }
  const double h = z_top - domain.lo.z();
  g.n.z() = std::max(1, static_cast<int>(std::ceil(h / width - 1.0e-9)));
  g.width.z() = width;
  if (domain.periodic[2]) {
    const double l = domain.hi.z() - domain.lo.z();
    g.n.z() = std::max(1, static_cast<int>(std::lround(l / width)));
    g.width.z() = l / g.n.z();
  }
  return g;
}

double historyValue(const std::vector<double>& times, const std::vector<double>& values, double t) {
  if (values.empty()) return 0.0;
  if (times.size() != values.size() || !(t >= times.front())) return values.front();
  // The last point at or before t: from there to the next point (a later time) it is linear.
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  if (k + 1 == times.size()) return values.back();
  const double s = (t - times[k]) / (times[k + 1] - times[k]);
  return values[k] + s * (values[k + 1] - values[k]);
}

double historyIntegral(const std::vector<double>& times, const std::vector<double>& values,
                       double t0, double t1) {
  if (values.empty() || !(t1 > t0)) return 0.0;
  if (times.size() != values.size()) return values.front() * (t1 - t0);
  const std::size_t n = times.size();
  double sum = 0.0;
  // Held before the first point and after the last.
  if (t0 < times.front()) sum += values.front() * (std::min(t1, times.front()) - t0);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double a = std::max(t0, times[k]), b = std::min(t1, times[k + 1]);
    if (!(b > a)) continue;  // outside [t0, t1], or a step (no width)
    const double slope = (values[k + 1] - values[k]) / (times[k + 1] - times[k]);
    const double fa = values[k] + (a - times[k]) * slope;
    const double fb = values[k] + (b - times[k]) * slope;
    sum += (b - a) * (0.5 * (fa + fb));
  }
  if (t1 > times.back()) sum += values.back() * (t1 - std::max(t0, times.back()));
  return sum;
}

double facePressure(const FaceBoundary& face, double t) {
  switch (face.condition) {
    case FaceCondition::kClosed:
    case FaceCondition::kInflowHistory:
      return 0.0;
    case FaceCondition::kDrained:
      return face.values.empty() ? 0.0 : face.values.front();
    case FaceCondition::kPressureHistory:
      return historyValue(face.times, face.values, t);
  }
  return 0.0;
}

WaterSource windowSource(const Vec3i& cell, double rate, double t_start, double t_end) {
  WaterSource s;
  s.cell = cell;
  s.times = {t_start, t_start, t_end, t_end};
  s.rates = {0.0, rate, rate, 0.0};
  return s;
}

double cellPorosity(const FluidModel& fluid, const FluidState& state, int cell) {
  return state.pore_volume[cell] / fluid.grid.cellVolume();
}

double cellVoidRatio(const FluidModel& fluid, const FluidState& state, int cell) {
  return state.pore_volume[cell] / (fluid.grid.cellVolume() - state.pore_volume[cell]);
}

double totalWaterVolume(const FluidState& state) {
  return std::accumulate(state.water_volume.begin(), state.water_volume.end(), 0.0);
}

double waterBalanceError(const FluidState& state) {
  return totalWaterVolume(state) - state.initial_water - state.boundary_inflow -
         state.source_inflow;
}

OpenFaces openFaces(const FluidModel& fm) {
  const CellGrid& g = fm.grid;
  OpenFaces o;
  for (int a = 0; a < 3; ++a) {
    if (g.periodic[a]) continue;
    if (fixesPressure(fm.faces[2 * a])) o.lo[a] = g.origin[a];
    if (fixesPressure(fm.faces[2 * a + 1])) o.hi[a] = g.origin[a] + g.n[a] * g.width[a];
  }
  return o;
}

double waterUnitWeight(const Model& model) { return model.fluid.density * model.gravity.norm(); }

double permeabilityFactor(const FluidModel& fluid, double porosity) {
  if (!fluid.kozeny_carman) return 1.0;
  auto f = [&](double n) {
    n = std::clamp(n, 0.05, fluid.kozeny_porosity_max);
    return n * n * n / ((1.0 - n) * (1.0 - n));
  };
  return f(porosity) / f(fluid.kozeny_reference_porosity);
}

void initFluid(const Model& model, State& state, Workspace& ws) {
  const FluidModel& fm = model.fluid;
  const CellGrid& g = fm.grid;
  if (g.n.minCoeff() < 1 || !(g.width.minCoeff() > 0.0)) {
    throw std::invalid_argument("fluid grid needs at least one cell of positive width per axis");
  }
  if (!(fm.bulk_modulus > 0.0) || !(fm.density > 0.0) || !(fm.permeability.minCoeff() >= 0.0)) {
    throw std::invalid_argument("water needs E_w > 0, rho_w > 0 and K >= 0");
  }
  if (!(waterUnitWeight(model) > 0.0)) {
    throw std::invalid_argument("Darcy's K needs gravity (gamma_w = rho_w |g| > 0)");
  }
  for (int a = 0; a < 3; ++a) {
    if (g.periodic[a] != model.domain.periodic[a]) {
      throw std::invalid_argument("fluid grid periodicity must match the domain's");
    }
    if (g.periodic[a]) {
      const double l = model.domain.hi[a] - model.domain.lo[a];
      if (std::fabs(g.origin[a] - model.domain.lo[a]) > 1e-9 * l ||
          std::fabs(g.n[a] * g.width[a] - l) > 1e-9 * l) {
        throw std::invalid_argument("a periodic fluid axis must span the domain exactly");
      }
    }
  }
  const double r_max =
      state.radius.empty() ? 0.0 : *std::max_element(state.radius.begin(), state.radius.end());
  if (!fm.centre_rule && 2.0 * r_max > g.width.minCoeff()) {
    throw std::invalid_argument("fluid cells must be at least one particle diameter wide");
  }
  for (const WaterSource& s : fm.sources) {
    if ((s.cell.array() < 0).any() || (s.cell.array() >= g.n.array()).any()) {
      throw std::invalid_argument("water source outside the grid");
    }
  }
  FluidState& fs = state.fluid;
  const std::size_t n = static_cast<std::size_t>(g.count());
  fs.pressure.assign(n, 0.0);
  fs.pore_volume.assign(n, g.cellVolume());
  fs.water_volume.assign(n, 0.0);
  for (int a = 0; a < 3; ++a) {
    fs.face_flow[a].assign(n, 0.0);
    fs.low_face_flow[a].assign(n, 0.0);
  }
  ws.fluid = FluidWorkspace{};
  computePoreVolumes(model, state, ws);
  fs.water_volume = fs.pore_volume;
  fs.face_solid_area = ws.fluid.face_solid_area;
  fs.time = state.time;
  resetWaterBalance(fs);
}

void setCellPressure(const FluidModel& fluid, FluidState& state, int cell, double u) {
  state.water_volume[cell] = state.pore_volume[cell] * (1.0 + u / fluid.bulk_modulus);
  state.pressure[cell] = fluid.bulk_modulus * (state.water_volume[cell] - state.pore_volume[cell]) /
                         state.pore_volume[cell];
}

void resetWaterBalance(FluidState& state) {
  state.initial_water = totalWaterVolume(state);
  state.boundary_inflow = 0.0;
  state.source_inflow = 0.0;
}

}  // namespace qs::core
