// What the history rows measure (latestHistory), the captions, the probes and the section.
#include "app/sim/internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "app/sim/error.h"
#include "app/sim/internal.h"
#include "core/measure.h"
#include "core/stress.h"

namespace qs::app {

// Cells that hold the specimen. In the test: the cells whose centres lie below the loading plate
// (cyclic torsion) or wholly below the packed top (sand boiling), a fixed set, so that the averages do
// not jump as a cell's porosity crosses a threshold. While packing: solid fraction above 20 %.
bool specimenCell(const Simulation& sim, int c) {
  const core::FluidModel& fm = sim.model.fluid;
  const Controller& ctl = sim.control;
  if (!testPhase(ctl.phase)) return core::cellPorosity(fm, sim.state.fluid, c) < 0.8;
  const core::CellGrid& g = fm.grid;
  if (sim.scenario.procedure == Procedure::kCyclicTorsion) {
    return g.origin.z() + (g.cell(c).z() + 0.5) * g.width.z() < ctl.plate_level;
  }
  // Sand boiling: cells wholly below the packed top (grains lifted above it leave the set).
  return g.origin.z() + (g.cell(c).z() + 1.0) * g.width.z() <= ctl.specimen_top;
}

HistoryRow latestHistory(const Simulation& sim) {
  const core::State& st = sim.state;
  const core::Model& m = sim.model;
  const Controller& c = sim.control;
  HistoryRow r;
  r.time = st.time;
  r.phase = static_cast<int>(c.phase);
  r.shear_displacement = c.shear_displacement;
  const Box b = boxOf(sim.scenario);
  r.shear_stress_base = core::basePlateForce(m, st, sim.ws).x() / (b.lx * b.ly);
  core::StressRegion region;
  if (testPhase(c.phase)) {
    region.lo = c.stress_lo;
    region.hi = c.stress_hi;
  } else {
    region.lo = Vec3::Zero();
    region.hi = Vec3(b.lx, b.ly, std::max(core::specimenTop(st), 1e-9));
  }
  const core::Mat3 sig = core::contactStress(m, st, sim.ws, region);
  r.sigma_v_eff = core::verticalStress(sig);
  r.p_eff = core::meanStress(sig);
  r.q = sig(2, 2) - 0.5 * (sig(0, 0) + sig(1, 1));
  const core::FluidModel& fm = m.fluid;
  const core::FluidState& fs = st.fluid;
  if (m.fluid.enabled && static_cast<int>(fs.pressure.size()) == fm.grid.count() &&
      static_cast<int>(fs.pore_volume.size()) == fm.grid.count()) {
    double u_sum = 0.0, pv = 0.0, solid = 0.0;
    int n = 0;
    const double vc = fm.grid.cellVolume();
    for (int cell = 0; cell < fm.grid.count(); ++cell) {
      if (!specimenCell(sim, cell)) continue;
      u_sum += fs.pressure[cell];
      pv += fs.pore_volume[cell];
      solid += vc - fs.pore_volume[cell];
      ++n;
    }
    r.u_mean = n ? u_sum / n : 0.0;
    r.void_ratio = solid > 0.0 ? pv / solid : 0.0;
    r.water_volume = core::totalWaterVolume(fs);
    r.boundary_inflow = fs.boundary_inflow;
    r.source_inflow = fs.source_inflow;
    r.water_balance_error = core::waterBalanceError(fs);
    for (const Cell& p : sim.scenario.probes) {
      double u = 0.0, e = 0.0;
      cellValues(sim, p.j, p.k, p.l, u, e);
      r.probe_u.push_back(u);
      r.probe_e.push_back(e);
    }
  } else {
    r.probe_u.assign(sim.scenario.probes.size(), 0.0);
    r.probe_e.assign(sim.scenario.probes.size(), 0.0);
  }
  if (sim.scenario.procedure == Procedure::kCyclicTorsion && testPhase(c.phase)) {
    // The specimen between the base, the plate and the side membranes, as the laboratory
    // follows it (by its boundaries' motion, or the water it takes in): its volume changes by
    // the plate's travel over the plate area and the sides' outward travel over their pass-on
    // areas (the volume their motion gives the water: boundary.h), from the test's start.
    // Unlike a fixed set of cells, this does not change when the plate moves into them.
    const double plate_z = plateTravel(st);
    double dv = plate_z * (b.lx * b.ly);
    for (std::size_t i = 0; i < st.size(); ++i) {
      const core::ElementType t = st.type[i];
      if (t != core::ElementType::kSideLow && t != core::ElementType::kSideHigh) continue;
      const double out = t == core::ElementType::kSideLow ? -st.travel[i].y() : st.travel[i].y();
      dv += std::numbers::pi * st.radius[i] * st.radius[i] * (out - c.side_entry[i]);
    }
    r.void_ratio = c.solid_volume0 > 0.0 ? c.e0_test + dv / c.solid_volume0 : r.void_ratio;
    r.settlement = -plate_z;
  }
  r.r_u = c.sigma_v0 > 0.0 ? (r.u_mean - c.u0) / c.sigma_v0 : 0.0;
  r.sigma_v_eff0 = c.sigma_v0_measured;
  r.kinetic_energy = core::kineticEnergy(st);
  r.coordination = core::coordinationNumber(st, sim.ws);
  if (!c.strip.empty()) {
    double dz = 0.0;
    for (std::size_t k = 0; k < c.strip.size(); ++k) dz += st.travel[c.strip[k]].z() - c.strip_travel0[k].z();
    r.strip_dz_mean = dz / c.strip.size();
  }
  return r;
}

std::string phaseCaption(const Simulation& sim) {
  const Scenario& s = sim.scenario;
  switch (sim.control.phase) {
    case Phase::kPacking: return "packing: elements settle into water";
    case Phase::kConsolidating:
      return s.procedure == Procedure::kCyclicTorsion ? "consolidating under P_c and the vertical stress"
                                                      : "resting before injection";
    case Phase::kLoading:
      return sim.control.liquefied ? "liquefied: effective stress lost, pore pressure carries the load"
                                   : "loading: undrained cyclic shear, pore pressure rising";
    case Phase::kInjecting: return "boiling: water injected, seepage lifts the grains";
    case Phase::kDone: return "done";
  }
  return "";
}

bool cellValues(const Simulation& sim, int j, int k, int l, double& u, double& e) {
  const core::FluidModel& fm = sim.model.fluid;
  const core::FluidState& fs = sim.state.fluid;
  const core::Vec3i n = fm.grid.n;
  if (j < 1 || k < 1 || l < 1 || j > n[0] || k > n[1] || l > n[2]) return false;
  const int c = fm.grid.index(j - 1, k - 1, l - 1);
  if (c >= static_cast<int>(fs.pressure.size()) || c >= static_cast<int>(fs.pore_volume.size())) return false;
  u = fs.pressure[c];
  e = core::cellVoidRatio(fm, fs, c);
  return true;
}

void sectionBox(const Simulation& sim, core::Vec3& lo, core::Vec3& hi) {
  const core::CellGrid& grid = sim.model.fluid.grid;
  lo = core::Vec3::Constant(1e300);
  hi = core::Vec3::Constant(-1e300);
  for (const Cell& c : sim.scenario.strip) {
    const core::Vec3 a = grid.origin + core::Vec3(c.j - 1, c.k - 1, c.l - 1).cwiseProduct(grid.width);
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a + grid.width);
  }
  if (sim.scenario.strip.empty() || !(lo.x() <= hi.x())) {
    lo = sim.model.domain.lo;
    hi = sim.model.domain.hi;
    const double mid = 0.5 * (lo.y() + hi.y());
    const double half = 0.5 * std::max(grid.width.y(), 4.0 * sim.scenario.radius_mean);
    lo.y() = mid - half;
    hi.y() = mid + half;
  }
}

}  // namespace qs::app
