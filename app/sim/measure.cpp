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
#include "core/pore_water.h"
#include "core/stress.h"

namespace qs::app {

// Cells that hold the specimen. In the test: the cells whose centres lie below the loading plate
// (cyclic torsion, the oedometer) or wholly below the packed top (sand boiling, seepage), a fixed set, so that the averages do
// not jump as a cell's porosity crosses a threshold. While packing: solid fraction above 20 %.
bool specimenCell(const Simulation& sim, int c) {
  const core::FluidModel& fm = sim.model.fluid;
  const Controller& ctl = sim.control;
  if (!testPhase(ctl.phase)) return core::cellPorosity(fm, sim.state.fluid, c) < 0.8;
  const core::CellGrid& g = fm.grid;
  if (hasPlate(sim.scenario.procedure)) {
    return g.origin.z() + (g.cell(c).z() + 0.5) * g.width.z() < ctl.plate_level;
  }
  // A free surface: cells wholly below the packed top (grains lifted above it leave the set).
  return g.origin.z() + (g.cell(c).z() + 1.0) * g.width.z() <= ctl.specimen_top;
}

double bedVoidRatio(const Simulation& sim) {
  const core::CellGrid& g = sim.model.fluid.grid;
  const double total = g.cellVolume() * g.count();
  const double solid = core::solidVolume(sim.state);
  return solid > 0.0 ? (total - solid) / solid : 0.0;
}

namespace {

// The mean upward hydraulic gradient over the grid: the head from the base to the top, over
// the height between where each is taken (a face that fixes its pressure at the face, else the
// mean of its layer of cells at their centres), -.
double meanGradient(const Simulation& sim) {
  const core::FluidModel& fm = sim.model.fluid;
  const core::CellGrid& g = fm.grid;
  const std::vector<double>& u = sim.state.fluid.pressure;
  if (static_cast<int>(u.size()) != g.count()) return 0.0;
  const int layer = g.n.x() * g.n.y();
  const auto end = [&](int face, int l, double& u_end, double& z_end) {
    if (core::fixesPressure(fm.faces[face])) {
      u_end = core::facePressure(fm.faces[face], sim.state.time);
      z_end = g.origin.z() + (face == 5 ? g.n.z() : 0) * g.width.z();
      return;
    }
    double sum = 0.0;
    for (int i = 0; i < layer; ++i) sum += u[l * layer + i];
    u_end = sum / layer;
    z_end = g.origin.z() + (l + 0.5) * g.width.z();
  };
  double u_base, z_base, u_top, z_top;
  end(4, 0, u_base, z_base);
  end(5, g.n.z() - 1, u_top, z_top);
  const double gamma_w = fm.density * sim.model.gravity.norm();
  return z_top > z_base ? (u_base - u_top) / (gamma_w * (z_top - z_base)) : 0.0;
}

// The columns of a bed on its base (the seepage's and the oedometer's, measured in every test):
// the gradient, the base's load, the grains' weight in water, the water's push on them, the
// bed's height and the largest rise of a grain.
void bedColumns(const Simulation& sim, HistoryRow& r) {
  const core::State& st = sim.state;
  const core::Model& m = sim.model;
  const Box b = boxOf(sim.scenario);
  const double area = b.lx * b.ly;
  const double g = m.gravity.norm();
  r.gradient = meanGradient(sim);
  r.critical_gradient = sim.control.critical_gradient;
  r.base_stress = core::wallNormalForce(m, st, 0) / area;
  double weight = 0.0, volume = 0.0, moment = 0.0, lift = 0.0;
  for (std::size_t i = 0; i < st.size(); ++i) {
    const double rad = st.radius[i];
    const double v = 4.0 / 3.0 * std::numbers::pi * rad * rad * rad;
    weight += (st.mass[i] - m.fluid.density * v) * g;
    volume += v;
    moment += v * st.x[i].z();
    lift = std::max(lift, st.travel[i].z());
  }
  r.buoyant_weight = weight / area;
  r.seepage_force = core::excessWaterForce(m, st, sim.ws).z() / area;
  r.bed_height = volume > 0.0 ? 2.0 * moment / volume : 0.0;
  r.max_lift = lift;
  double surface = 0.0;
  for (std::uint32_t i : sim.control.surface) surface = std::max(surface, st.travel[i].z());
  r.surface_lift = surface;
  const Controller& c = sim.control;
  if (c.gauge.size() > 1) {
    // Least squares of the displacement against the height: strain = -cov(z0, dz) / var(z0).
    double mz = 0.0, md = 0.0;
    for (std::size_t k = 0; k < c.gauge.size(); ++k) {
      mz += c.gauge_z0[k];
      md += st.travel[c.gauge[k]].z();
    }
    mz /= static_cast<double>(c.gauge.size());
    md /= static_cast<double>(c.gauge.size());
    double cov = 0.0, var = 0.0;
    for (std::size_t k = 0; k < c.gauge.size(); ++k) {
      const double a = c.gauge_z0[k] - mz;
      cov += a * (st.travel[c.gauge[k]].z() - md);
      var += a * a;
    }
    r.gauge_strain = var > 0.0 ? -cov / var : 0.0;
  }
}

}  // namespace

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
  if (hasPlate(sim.scenario.procedure) && testPhase(c.phase)) {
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
  if (testPhase(c.phase)) bedColumns(sim, r);
  if (!c.strip.empty()) {
    double dz = 0.0;
    for (std::size_t k = 0; k < c.strip.size(); ++k) dz += st.travel[c.strip[k]].z() - c.strip_travel0[k].z();
    r.strip_dz_mean = dz / c.strip.size();
  }
  return r;
}

std::string phaseCaption(const Simulation& sim) {
  const Procedure p = sim.scenario.procedure;
  switch (sim.control.phase) {
    case Phase::kPacking: return "packing: elements settle into water";
    case Phase::kConsolidating:
      switch (p) {
        case Procedure::kCyclicTorsion: return "consolidating under P_c and the vertical stress";
        case Procedure::kConsolidation: return "seating the loading plate, drained";
        case Procedure::kSeepage: return "resting before the seepage";
        default: return "resting before injection";
      }
    case Phase::kLoading:
      if (p == Procedure::kSeepage) return "seepage: the base's water pressure rising";
      if (p == Procedure::kConsolidation) return "consolidating under the step load, drained through the top";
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
