// The procedures over time: which phase runs, what the model holds in each phase, when a phase
// ends, and the history rows. core/ does the physics of a step; this file decides, between steps,
// what the boundaries do (seed: preparation of the specimen, numerical simulation, sand boiling).
#include "app/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>

#include "app/sim/error.h"
#include "core/contact_law.h"
#include "core/measure.h"
#include "core/particles.h"
#include "core/procedure.h"
#include "core/step.h"
#include "core/stress.h"

namespace qs::app {

namespace {

using core::Vec3;

// Geometry of the packing region (fixed by the scenario).
struct Box {
  double lx, ly, lattice_top;
};
Box boxOf(const Scenario& s) {
  return {2.0 * s.lattice[0] * s.spacing, 2.0 * s.lattice[1] * s.spacing,
          2.0 * s.lattice[2] * s.spacing};
}

std::int64_t stepsOf(double t, double dt) { return static_cast<std::int64_t>(std::llround(t / dt)); }

std::int64_t outputSteps(const Scenario& s) { return stepsIn(s.output_interval, s.dt); }

// The test grid: cells over [0,Lx] x [0,Ly] x [0, top + margin].
core::CellGrid testGrid(const Scenario& s, double top) {
  const Box b = boxOf(s);
  core::CellGrid g;
  g.origin = Vec3::Zero();
  g.n = core::Vec3i(s.cells[0], s.cells[1], s.cells[2]);
  g.width = Vec3(b.lx / s.cells[0], b.ly / s.cells[1], (top + 0.5 * s.radius_mean) / s.cells[2]);
  g.periodic = {true, false, false};
  return g;
}

// The packing grid: the same x and y cells, z cells of the x width up to the lattice top.
core::CellGrid packingGrid(const Scenario& s) {
  const Box b = boxOf(s);
  core::CellGrid g;
  g.origin = Vec3::Zero();
  const double w = b.lx / s.cells[0];
  // One cell of clear water above the highest placed element, so that the drained top face is
  // not right at the grains (a steep gradient there would lift the top layer).
  const int nz = std::max(1, static_cast<int>(std::ceil(b.lattice_top / w))) + 1;
  g.n = core::Vec3i(s.cells[0], s.cells[1], nz);
  g.width = Vec3(w, b.ly / s.cells[1], w);
  g.periodic = {true, false, false};
  return g;
}

bool testPhase(Phase p) { return p != Phase::kPacking; }

// The element types of cyclic torsion (seed Fig. 7): the base, the plate above its level, the
// sides within cyclic.side_thickness of y = 0 and y = L_y.
core::TypeRule typeRule(const Simulation& sim) {
  const Scenario& s = sim.scenario;
  core::TypeRule rule;
  rule.base_z = 0.0;
  rule.base_tolerance = 0.05 * s.radius_mean;
  rule.plate_level = sim.control.plate_level;
  rule.y_low = 0.0;
  rule.y_high = boxOf(s).ly;
  rule.y_c = s.side_thickness;
  return rule;
}

// The grid face of each named face (scenario.h, kFaceNames): -y, +y, -z, +z.
constexpr std::array<int, 4> kFaceIndex = {2, 3, 4, 5};

// The faces of a test phase: the first phase's (consolidation, or the rest before injection),
// then the test's.
const FaceSet& phaseFaces(const Scenario& s, Phase p) {
  return p == Phase::kConsolidating ? s.faces_consolidation : s.faces_test;
}

core::FaceBoundary coreFace(const FaceSpec& spec) {
  core::FaceBoundary f;
  switch (spec.kind) {
    case FaceSpec::Kind::kClosed: f.condition = core::FaceCondition::kClosed; break;
    case FaceSpec::Kind::kDrained:
      f.condition = core::FaceCondition::kDrained;
      f.values = {spec.pressure};
      break;
    case FaceSpec::Kind::kPressure: f.condition = core::FaceCondition::kPressureHistory; break;
    case FaceSpec::Kind::kInflow: f.condition = core::FaceCondition::kInflowHistory; break;
  }
  for (const auto& [t, v] : spec.history) {
    f.times.push_back(t);
    f.values.push_back(v);
  }
  return f;
}

// Does the water pass through this face (its pressure is fixed), or does it stop there?
bool passesWater(const FaceSpec& spec) {
  return spec.kind == FaceSpec::Kind::kDrained || spec.kind == FaceSpec::Kind::kPressure;
}

// The rigid loading plate's vertical travel since the test began (that of its first element;
// they all move together), m. 0 without a plate.
double plateTravel(const core::State& st) {
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st.type[i] == core::ElementType::kLoadingPlate) return st.travel[i].z();
  }
  return 0.0;
}

// Fraction (0..1) of the test loads applied: ramped over the first half of consolidation so
// the specimen is not hit by a step load.
double loadRamp(const Simulation& sim) {
  if (sim.control.phase != Phase::kConsolidating) return 1.0;
  const double t_ramp = 0.5 * sim.scenario.consolidation_time;
  if (t_ramp <= 0.0) return 1.0;
  return std::min(1.0, sim.state.time / t_ramp);
}

// The loads of the coming step that depend on time: the confining pressure and the plate's
// weight, ramped up over the first half of consolidation (core::Inputs).
void setTimeDependentLoads(Simulation& sim) {
  core::Inputs& in = sim.inputs;
  if (sim.scenario.procedure != Procedure::kCyclicTorsion || !testPhase(sim.control.phase)) {
    in.confining_pressure = 0.0;
    in.plate_weight_factor = 1.0;
    return;
  }
  const double ramp = loadRamp(sim);
  in.confining_pressure = ramp * sim.live.confining_pressure;
  const double g = sim.model.gravity.norm();
  const double a = sim.model.boundary.plate_area;
  in.plate_weight_factor = core::plateWeightFactor(sim.state, ramp * sim.live.vertical_stress, a,
                                                   g, sim.model.fluid.density);
}

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void divergenceCheck(const Simulation& sim) {
  const core::State& st = sim.state;
  const core::Domain& d = sim.model.domain;
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (!finite(st.x[i]) || !finite(st.v[i]) || !finite(st.w[i])) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "element %zu has a non-finite position or velocity at t = %.6g s (step %lld)",
                    i, st.time, static_cast<long long>(st.step));
      throw DivergedError(buf);
    }
    for (int a = 0; a < 3; ++a) {
      if (d.periodic[a]) continue;
      if (st.x[i][a] < d.lo[a] || st.x[i][a] > d.hi[a]) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "element %zu escaped the region along %c (%.6g m outside [%.6g, %.6g]) at t = %.6g s (step %lld)",
                      i, "xyz"[a], st.x[i][a], d.lo[a], d.hi[a], st.time, static_cast<long long>(st.step));
        throw DivergedError(buf);
      }
    }
  }
  for (double u : st.fluid.pressure) {
    if (!std::isfinite(u)) {
      throw DivergedError("a cell's excess pore pressure is not finite at t = " + std::to_string(st.time) + " s");
    }
  }
}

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

void beginTest(Simulation& sim);

// From a phase whose faces are `before` to one whose faces are `after`: a boundary whose face
// stops the water from now on (and let it through before) starts to move the water's boundary
// from where it is now, so that no cell's pore volume jumps.
void closeWaterBoundaries(Simulation& sim, const FaceSet& before, const FaceSet& after) {
  core::State& st = sim.state;
  std::vector<double>& ref = sim.control.water_boundary_reference;
  ref.resize(st.size(), 0.0);
  for (std::size_t i = 0; i < st.size(); ++i) {
    const int f = core::BoundaryModel::kFaceOf[static_cast<int>(st.type[i])];
    if (f < 0) continue;
    const int named = f == 5 ? 3 : f - 2;  // kFaceIndex's inverse
    if (passesWater(before[named]) && !passesWater(after[named])) {
      ref[i] = st.travel[i][f / 2];
    }
  }
}

void beginLoading(Simulation& sim) {
  Controller& c = sim.control;
  const Scenario& s = sim.scenario;
  const Phase before = c.phase;
  c.phase = Phase::kLoading;
  c.phase_start_step = sim.state.step;
  if (before == Phase::kConsolidating) {
    closeWaterBoundaries(sim, s.faces_consolidation, s.faces_test);
  }
  configureModel(sim);
  // r_u's basis: the applied vertical effective stress now (the plate's vertical stress less
  // the excess pore pressure that consolidation has left), as the laboratory takes it.
  const HistoryRow r = latestHistory(sim);
  c.u0 = r.u_mean;
  c.sigma_v0 = sim.live.vertical_stress - r.u_mean;
  c.sigma_v0_measured = r.sigma_v_eff;
  c.void_ratio0 = r.void_ratio;
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "t = %.4f s: cyclic loading begins (applied sigma'_v0 = %.4g kPa, measured %.4g kPa, "
                "e = %.4f)",
                sim.state.time, c.sigma_v0 / 1e3, r.sigma_v_eff / 1e3, r.void_ratio);
  sim.log.push_back(buf);
}

void finishPacking(Simulation& sim) {
  sim.log.push_back("t = " + std::to_string(sim.state.time) + " s: packing finished (" +
                    std::to_string(sim.state.size()) + " elements, top at " +
                    std::to_string(core::specimenTop(sim.state)) + " m)");
  if (sim.scenario.procedure == Procedure::kPacking) {
    sim.control.phase = Phase::kDone;
    return;
  }
  sim.packed = sim.state;
  sim.packed_pending = true;
  sim.packing_history = sim.history;
  beginTest(sim);
}

void beginTest(Simulation& sim) {
  const Scenario& s = sim.scenario;
  core::State& st = sim.state;
  const Box b = boxOf(s);
  Controller& c = sim.control;
  c.specimen_top = core::specimenTop(st);
  c.plate_level = c.specimen_top - s.plate_thickness;
  // Love-Weber region (history.h): the interior, a grain layer or more clear of the base (whose
  // wall contacts are not pairs), the loading plate and the sides, where the pair estimate is
  // unbiased.
  const double m = 2.0 * s.radius_mean;
  // The test's clock starts at zero from the packed specimen.
  st.time = 0.0;
  st.step = 0;
  st.fluid = core::FluidState{};
  // Displacements count from the packed specimen (the water's boundary follows them, boundary.h).
  std::fill(st.travel.begin(), st.travel.end(), Vec3::Zero());
  c.phase_start_step = 0;
  c.water_boundary_reference.assign(st.size(), 0.0);
  c.side_entry.assign(st.size(), 0.0);
  c.u0 = c.sigma_v0 = c.sigma_v0_measured = c.void_ratio0 = 0.0;
  if (s.procedure == Procedure::kCyclicTorsion) {
    core::assignElementTypes(st, typeRule(sim));
    c.phase = s.consolidation_time > 0.0 ? Phase::kConsolidating : Phase::kLoading;
    // The whole width: the y sides carry less of the vertical load than the interior (their
    // elements are held by a force, not by a wall), so only the whole cross-section's average
    // is the plate's load.
    c.stress_lo = Vec3(0.0, 0.0, 3.0 * s.radius_mean);
    c.stress_hi = Vec3(b.lx, b.ly, c.plate_level - s.radius_mean);
  } else {
    std::fill(st.type.begin(), st.type.end(), core::ElementType::kInterior);
    c.phase = s.injection_start > 0.0 ? Phase::kConsolidating : Phase::kInjecting;
    c.stress_lo = Vec3(0.0, m, 3.0 * s.radius_mean);
    c.stress_hi = Vec3(b.lx, b.ly - m, c.specimen_top - 2.0 * s.radius_mean);
  }
  sim.history.rows.clear();
  sim.ws = core::Workspace{};
  configureModel(sim);
  if (s.procedure == Procedure::kSandBoiling) {
    // The strip: elements whose centres lie in the strip's cells.
    const core::CellGrid& g = sim.model.fluid.grid;
    c.strip.clear();
    c.strip_travel0.clear();
    c.strip_x0.clear();
    for (std::uint32_t i = 0; i < st.size(); ++i) {
      const core::Vec3i ci = g.cellOf(st.x[i]);
      for (const Cell& sc : s.strip) {
        if (ci[0] == sc.j - 1 && ci[1] == sc.k - 1 && ci[2] == sc.l - 1) {
          c.strip.push_back(i);
          c.strip_travel0.push_back(st.travel[i]);
          c.strip_x0.push_back(st.x[i]);
          break;
        }
      }
    }
  }
  setTimeDependentLoads(sim);
  core::evaluateForces(sim.model, st, sim.ws, sim.inputs);
  // The specimen's void ratio and solid volume now, over its cells (latestHistory follows its
  // volume from here).
  {
    const core::FluidModel& fm = sim.model.fluid;
    double pv = 0.0, solid = 0.0;
    for (int cell = 0; cell < fm.grid.count(); ++cell) {
      if (!specimenCell(sim, cell)) continue;
      pv += st.fluid.pore_volume[cell];
      solid += fm.grid.cellVolume() - st.fluid.pore_volume[cell];
    }
    c.e0_test = solid > 0.0 ? pv / solid : 0.0;
    c.solid_volume0 = solid;
  }
  sim.log.push_back(std::string("test begins from the packed specimen: ") + phaseCaption(sim));
  if (c.phase == Phase::kLoading) beginLoading(sim);
  sim.history.rows.push_back(latestHistory(sim));
}

void controlBeforeStep(Simulation& sim) {
  Controller& c = sim.control;
  core::Inputs& in = sim.inputs;
  setTimeDependentLoads(sim);
  if (c.phase == Phase::kLoading && sim.scenario.procedure == Procedure::kCyclicTorsion) {
    // Sinusoidal shear displacement A sin(phi): velocity at mid-step, phase accumulated so that
    // a live change of period or amplitude continues smoothly.
    const double dt = sim.model.dt;
    const double omega = 2.0 * std::numbers::pi / sim.live.period;
    const double phi_mid = c.shear_phase + 0.5 * omega * dt;
    in.plate_velocity_x = sim.live.amplitude * omega * std::cos(phi_mid);
    c.shear_phase += omega * dt;
    c.shear_displacement += in.plate_velocity_x * dt;
  } else {
    in.plate_velocity_x = 0.0;
  }
}

// Cyclic torsion: interior elements that got out between the side elements join the sides
// (core::joinSides), moving the water's boundary from where they are now (no cell's pore volume
// jumps) and counted in the specimen's volume from there.
void joinSides(Simulation& sim) {
  if (sim.scenario.procedure != Procedure::kCyclicTorsion || !testPhase(sim.control.phase)) return;
  static thread_local std::vector<std::uint32_t> joined;
  core::joinSides(sim.state, typeRule(sim), joined);
  if (joined.empty()) return;
  Controller& c = sim.control;
  const core::State& st = sim.state;
  for (std::uint32_t i : joined) {
    const bool low = st.type[i] == core::ElementType::kSideLow;
    c.water_boundary_reference[i] = st.travel[i].y();
    c.side_entry[i] = low ? -st.travel[i].y() : st.travel[i].y();
    char buf[160];
    std::snprintf(buf, sizeof buf, "t = %.4f s: element %u got out between the side elements and joins the %s side",
                  st.time, i, low ? "y = 0" : "y = L_y");
    sim.log.push_back(buf);
  }
  configureModel(sim);
}

void controlAfterStep(Simulation& sim) {
  joinSides(sim);
  const Scenario& s = sim.scenario;
  Controller& c = sim.control;
  const core::State& st = sim.state;
  const bool output = st.step % outputSteps(s) == 0;
  if (output) {
    divergenceCheck(sim);
    HistoryRow row = latestHistory(sim);
    sim.history.rows.push_back(row);
    if (c.phase == Phase::kPacking) {
      const double ke_per = st.size() ? row.kinetic_energy / st.size() : 0.0;
      double u_max = 0.0;
      for (double u : st.fluid.pressure) u_max = std::max(u_max, std::abs(u));
      const bool settled = ke_per < s.packing_ke_threshold && u_max < s.packing_u_threshold &&
                           st.time >= s.packing_min_time;
      if (settled || st.time >= s.packing_max_time - 0.5 * s.dt) {
        if (!settled) {
          sim.log.push_back("packing reached packing.max_time before the thresholds (KE per element " +
                            std::to_string(ke_per) + " J, max |u| " + std::to_string(u_max) + " Pa)");
        }
        finishPacking(sim);
        return;
      }
    }
    if (c.phase == Phase::kLoading && !c.liquefied && row.r_u >= s.liquefied_r_u) {
      c.liquefied = true;
      sim.log.push_back("t = " + std::to_string(st.time) + " s: liquefied (r_u = " + std::to_string(row.r_u) + ")");
    }
  }
  if (!testPhase(c.phase)) return;
  // Phase ends on step counts (exact, the same for every path through the run).
  if (c.phase == Phase::kConsolidating) {
    const double t_end = s.procedure == Procedure::kCyclicTorsion ? s.consolidation_time : s.injection_start;
    if (st.step >= stepsOf(t_end, s.dt)) {
      if (s.procedure == Procedure::kCyclicTorsion) {
        beginLoading(sim);
      } else {
        c.phase = Phase::kInjecting;
        c.phase_start_step = st.step;
        configureModel(sim);
        sim.log.push_back("t = " + std::to_string(st.time) + " s: injection begins");
      }
    }
  }
  const bool cycles_done = s.procedure == Procedure::kCyclicTorsion && c.phase == Phase::kLoading &&
                           c.shear_phase >= 2.0 * std::numbers::pi * s.cycles - 1e-9;
  if ((cycles_done || st.step >= stepsOf(s.end_time, s.dt)) && output) {
    c.phase = Phase::kDone;
    sim.log.push_back("t = " + std::to_string(st.time) + " s: done");
  }
}

}  // namespace

void configureModel(Simulation& sim) {
  const Scenario& s = sim.scenario;
  const Box b = boxOf(s);
  const Controller& c = sim.control;
  core::Model& m = sim.model;
  m = core::Model{};
  m.n_threads = s.threads;
  m.dt = s.dt;
  m.gravity = Vec3(0.0, 0.0, -9.81);
  m.skin = 0.2 * s.radius_mean;
  // Region: periodic x; y and z bounded with room for the sides to move and elements to rise.
  m.domain.lo = Vec3(0.0, -2.0 * s.spacing, 0.0 - s.spacing);
  m.domain.hi = Vec3(b.lx, b.ly + 2.0 * s.spacing, packingGrid(s).n.z() * (b.lx / s.cells[0]) + 4.0 * s.spacing);
  m.domain.periodic = {true, false, false};

  core::ContactLaw& law = m.contact;
  law.stiffness = core::StiffnessRule::kWave;
  law.damping = core::DampingRule::kCriticalFraction;
  law.youngs_modulus = s.youngs_modulus;
  law.poisson_ratio = s.poisson_ratio;
  law.grain_density = s.grain_density;
  law.damping_normal = s.damping;
  law.damping_tangential = s.damping;
  law.friction = c.phase == Phase::kPacking ? s.packing_friction : sim.live.friction;
  law.wall_friction = s.wall_friction;

  // Walls: the base, and the two y walls (rigid while packing and in sand boiling, replaced by
  // the prescribed-force sides in cyclic torsion).
  core::Wall base, y_lo, y_hi;
  base.point = Vec3::Zero();
  base.normal = Vec3::UnitZ();
  y_lo.point = Vec3::Zero();
  y_lo.normal = Vec3::UnitY();
  y_hi.point = Vec3(0.0, b.ly, 0.0);
  y_hi.normal = -Vec3::UnitY();
  const bool sides_prescribed = s.procedure == Procedure::kCyclicTorsion && testPhase(c.phase);
  y_lo.active = y_hi.active = !sides_prescribed;
  m.walls = {base, y_lo, y_hi};

  // Water.
  core::FluidModel& f = m.fluid;
  f.enabled = true;
  f.density = s.water_density;
  f.kozeny_carman = s.kozeny_carman;
  f.scheme = s.implicit ? core::FluidModel::Scheme::kImplicit : core::FluidModel::Scheme::kExplicit;
  for (auto& face : f.faces) face = core::FaceBoundary{};
  if (c.phase == Phase::kPacking) {
    f.enabled = s.packing_water;
    f.grid = packingGrid(s);
    f.bulk_modulus = s.packing_bulk_modulus;
    f.permeability = Vec3::Constant(s.packing_permeability);
    f.faces[5].condition = core::FaceCondition::kDrained;
  } else {
    f.grid = testGrid(s, c.specimen_top);
    f.bulk_modulus = sim.live.bulk_modulus;
    f.permeability = Vec3(sim.live.permeability[0], sim.live.permeability[1],
                          sim.live.permeability[2]);
    // Each face as the scenario gives it for this phase ([faces]).
    const FaceSet& faces = phaseFaces(s, c.phase);
    for (int i = 0; i < 4; ++i) f.faces[kFaceIndex[i]] = coreFace(faces[i]);
    for (const SourceSpec& sp : s.sources) {
      core::WaterSource src;
      src.cell = core::Vec3i(sp.cell.j - 1, sp.cell.k - 1, sp.cell.l - 1);
      for (const auto& [t, q] : sp.rate) {
        src.times.push_back(t);
        src.rates.push_back(q);
      }
      f.sources.push_back(src);
    }
    const bool injecting = s.procedure == Procedure::kSandBoiling &&
                           c.phase == Phase::kInjecting && sim.live.injection_on;
    if (injecting) {
      const core::Vec3i cell(sim.live.injection_cell[0] - 1, sim.live.injection_cell[1] - 1,
                             sim.live.injection_cell[2] - 1);
      f.sources.push_back(
          core::windowSource(cell, s.injection_rate, s.injection_start, s.injection_end));
    }
  }

  // Boundary conditions per element type.
  core::BoundaryModel& bm = m.boundary;
  if (sides_prescribed) {
    bm.fixed[static_cast<int>(core::ElementType::kBasePlate)] = true;
    bm.side_pressure = true;
    bm.moving_water_boundary = true;
    // Each boundary passes on the pressure of its face: the cells' at a closed face (the
    // membrane, the platen), the face's own where the water passes through (boundary.h).
    for (core::ElementType t : {core::ElementType::kLoadingPlate, core::ElementType::kSideLow,
                                core::ElementType::kSideHigh}) {
      const int ti = static_cast<int>(t);
      bm.water_load[ti] = core::fixesPressure(f.faces[core::BoundaryModel::kFaceOf[ti]])
                              ? core::BoundaryModel::WaterLoad::kFacePressure
                              : core::BoundaryModel::WaterLoad::kCellPressure;
    }
    bm.plate_area = b.lx * b.ly;
    bm.plate_projected_area = core::projectedArea(sim.state, core::ElementType::kLoadingPlate);
    bm.plate_prescribed_x = c.phase == Phase::kLoading;
    bm.plate_rigid = true;
    bm.water_boundary_reference = c.water_boundary_reference;
  }

  const double limit = core::stableTimeStep(m.contact, sim.state.radius, sim.state.mass);
  if (s.dt > limit) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s: key 'time.dt' = %.6g: expected at most the stable limit %.6g s",
                  s.source.c_str(), s.dt, limit);
    throw InputError(buf);
  }
  // A change of the grid invalidates the pore-water scratch; any change the contact law's.
  sim.ws.fluid = core::FluidWorkspace{};
}

Simulation makeSimulation(const Scenario& scenario, const core::State* packed) {
  Simulation sim;
  sim.scenario = scenario;
  sim.live = liveFromScenario(scenario);
  sim.applied = sim.live;
  for (const Cell& p : scenario.probes) {
    sim.history.probe_names.push_back(std::to_string(p.j) + "_" + std::to_string(p.k) + "_" + std::to_string(p.l));
  }
  const Box b = boxOf(scenario);
  core::LatticeSpec lat;
  lat.cells = scenario.lattice;
  lat.spacing = scenario.spacing;
  lat.lo = Vec3::Zero();
  lat.radii.mean = scenario.radius_mean;
  lat.radii.sd = scenario.radius_sd;
  lat.radii.r_min = scenario.radius_min;
  lat.radii.r_max = scenario.radius_max;
  lat.grain_density = scenario.grain_density;
  sim.state.rng.seed(scenario.seed);
  try {
    core::placeLattice(sim.state, lat, sim.state.rng);
  } catch (const std::invalid_argument& e) {
    throw InputError(scenario.source + ": [specimen]: " + e.what());
  }
  core::prepareState(sim.state, 3);
  (void)b;
  sim.control.phase = Phase::kPacking;
  configureModel(sim);
  // Near particles near in memory, and the threads' shares (by index) meeting across few planes.
  core::sortIntoSlabs(sim.state, sim.model.domain, 2.0 * scenario.radius_mean,
                      core::kOrderSlabs);
  if (packed && scenario.procedure != Procedure::kPacking) {
    sim.state = *packed;
    beginTest(sim);
    return sim;
  }
  core::evaluateForces(sim.model, sim.state, sim.ws);
  sim.history.rows.push_back(latestHistory(sim));
  return sim;
}

void advanceSimulation(Simulation& sim, std::int64_t n) {
  if (!sameLive(sim.live, sim.applied)) {
    sim.log.push_back("t = " + std::to_string(sim.state.time) + " s: " + describeEdit(sim.applied, sim.live));
    sim.applied = sim.live;
    configureModel(sim);
  }
  for (std::int64_t k = 0; k < n && sim.control.phase != Phase::kDone; ++k) {
    controlBeforeStep(sim);
    core::step(sim.model, sim.inputs, sim.state, sim.ws);
    controlAfterStep(sim);
  }
}

void checkDivergence(const Simulation& sim) { divergenceCheck(sim); }

std::int64_t stepsIn(double seconds, double dt) {
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(seconds / dt)));
}

bool simulationDone(const Simulation& sim) { return sim.control.phase == Phase::kDone; }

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
