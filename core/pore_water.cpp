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

double facePressure(const FaceBoundary& face, double t) {
  switch (face.condition) {
    case FaceCondition::kClosed:
      return 0.0;
    case FaceCondition::kDrained:
      return face.pressures.empty() ? 0.0 : face.pressures.front();
    case FaceCondition::kPressureHistory: {
      const auto& ts = face.times;
      const auto& ps = face.pressures;
      if (ps.empty()) return 0.0;
      if (ts.size() != ps.size() || t <= ts.front()) return ps.front();
      if (t >= ts.back()) return ps.back();
      const auto it = std::upper_bound(ts.begin(), ts.end(), t);
      const std::size_t k = static_cast<std::size_t>(it - ts.begin());
      const double s = (t - ts[k - 1]) / (ts[k] - ts[k - 1]);
      return ps[k - 1] + s * (ps[k] - ps[k - 1]);
    }
  }
  return 0.0;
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
