// The procedures over time (seed: preparation of the specimen, numerical simulation, sand
// boiling): which phase runs, when a phase ends, and what the boundaries do between steps. core/
// does the physics of a step.
#include "app/sim/internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>

#include "app/sim/error.h"
#include "app/sim/internal.h"
#include "core/measure.h"
#include "core/step.h"

namespace qs::app {

// Fraction (0..1) of the first phase's loads applied: ramped over its first half so the
// specimen is not hit by a step load (cyclic torsion's consolidation, the oedometer's seating).
double loadRamp(const Simulation& sim) {
  if (sim.control.phase != Phase::kConsolidating) return 1.0;
  const Scenario& s = sim.scenario;
  const double t_phase =
      s.procedure == Procedure::kConsolidation ? s.load_time : s.consolidation_time;
  const double t_ramp = 0.5 * t_phase;
  if (t_ramp <= 0.0) return 1.0;
  return std::min(1.0, sim.state.time / t_ramp);
}

// The loads of the coming step that depend on time: the confining pressure and the plate's
// weight (core::Inputs). Cyclic torsion ramps both up over the first half of consolidation; the
// oedometer ramps its seating stress up over the first half of the seating, then adds the step.
void setTimeDependentLoads(Simulation& sim) {
  core::Inputs& in = sim.inputs;
  const Scenario& s = sim.scenario;
  in.confining_pressure = 0.0;
  in.plate_weight_factor = 1.0;
  if (!hasPlate(s.procedure) || !testPhase(sim.control.phase)) return;
  const double ramp = loadRamp(sim);
  double sigma_v = 0.0;
  if (s.procedure == Procedure::kCyclicTorsion) {
    in.confining_pressure = ramp * sim.live.confining_pressure;
    sigma_v = ramp * sim.live.vertical_stress;
  } else {
    sigma_v = ramp * s.seating_stress;
    if (sim.control.phase != Phase::kConsolidating) sigma_v += s.load_stress;
  }
  const double g = sim.model.gravity.norm();
  const double a = sim.model.boundary.plate_area;
  in.plate_weight_factor = core::plateWeightFactor(sim.state, sigma_v, a, g, sim.model.fluid.density);
}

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

// The test's loading begins: cyclic torsion's shear, the oedometer's step, the seepage's ramp.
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
  const HistoryRow r = latestHistory(sim);
  c.u0 = r.u_mean;
  c.sigma_v0_measured = r.sigma_v_eff;
  c.void_ratio0 = r.void_ratio;
  char buf[240];
  switch (s.procedure) {
    case Procedure::kCyclicTorsion:
      // r_u's basis: the applied vertical effective stress now (the plate's vertical stress
      // less the excess pore pressure that consolidation has left), as the laboratory takes it.
      c.sigma_v0 = sim.live.vertical_stress - r.u_mean;
      std::snprintf(buf, sizeof buf,
                    "t = %.4f s: cyclic loading begins (applied sigma'_v0 = %.4g kPa, measured "
                    "%.4g kPa, e = %.4f)",
                    sim.state.time, c.sigma_v0 / 1e3, r.sigma_v_eff / 1e3, r.void_ratio);
      break;
    case Procedure::kConsolidation:
      // r_u = (u - u0) / the step: 1 while the water carries all of it, 1 - U as it drains.
      c.sigma_v0 = s.load_stress;
      std::snprintf(buf, sizeof buf,
                    "t = %.4f s: step load of %.4g kPa on the plate (seated at %.4g kPa, e = %.4f)",
                    sim.state.time, s.load_stress / 1e3, s.seating_stress / 1e3, r.void_ratio);
      break;
    default:
      c.sigma_v0 = 0.0;
      std::snprintf(buf, sizeof buf,
                    "t = %.4f s: the base's water pressure starts to rise (i_c = %.4f, the bed's "
                    "e = %.4f over the grid)",
                    sim.state.time, c.critical_gradient, bedVoidRatio(sim));
      break;
  }
  sim.log.push_back(buf);
}

void finishPacking(Simulation& sim) {
  sim.log.push_back("t = " + logNumber(sim.state.time) + " s: packing finished (" +
                    std::to_string(sim.state.size()) + " elements, top at " +
                    logNumber(core::specimenTop(sim.state)) + " m)");
  if (sim.scenario.procedure == Procedure::kPacking) {
    sim.control.phase_before_done = sim.control.phase;
    sim.control.phase = Phase::kDone;
    return;
  }
  sim.packed = sim.state;
  sim.packed_pending = true;
  sim.packing_history = sim.history;
  beginTest(sim);
}

void checkCellsInGrid(const Simulation& sim) {
  const Scenario& s = sim.scenario;
  const core::CellGrid& g = sim.model.fluid.grid;
  const core::Vec3i n = g.n;
  char buf[320];
  double r_max = 0.0;
  for (double r : sim.state.radius) r_max = std::max(r_max, r);
  if (2.0 * r_max > g.width.minCoeff()) {
    // The pore-volume stage shares a sphere among the cells it overlaps, at most two per axis.
    std::snprintf(buf, sizeof buf,
                  "%s: key 'water.cells' = [%d, %d, %d]: expected cells at least one grain "
                  "diameter (%.4g m) wide; the test's %d x %d x %d cells are %.4g x %.4g x %.4g m",
                  s.source.c_str(), s.cells[0], s.cells[1], s.cells[2], 2.0 * r_max, n.x(), n.y(),
                  n.z(), g.width.x(), g.width.y(), g.width.z());
    throw InputError(buf);
  }
  std::string key;
  Cell c;
  if (!cellOutside(s, {n.x(), n.y(), n.z()}, key, c)) return;
  std::snprintf(buf, sizeof buf,
                "%s: key '%s' = [%d, %d, %d]: expected a cell inside the test's %d x %d x %d "
                "cells (water.cells = [%d, %d, %d]; a z of 0 follows the specimen's top)",
                s.source.c_str(), key.c_str(), c.j, c.k, c.l, n.x(), n.y(), n.z(), s.cells[0],
                s.cells[1], s.cells[2]);
  throw InputError(buf);
}

namespace {

// The element types and the first phase of each procedure.
void assignTypesAndPhase(Simulation& sim) {
  const Scenario& s = sim.scenario;
  core::State& st = sim.state;
  Controller& c = sim.control;
  switch (s.procedure) {
    case Procedure::kCyclicTorsion:
      core::assignElementTypes(st, typeRule(sim));
      c.phase = s.consolidation_time > 0.0 ? Phase::kConsolidating : Phase::kLoading;
      break;
    case Procedure::kConsolidation: {
      // The oedometer: the top grains form the plate; no base or side types (the rigid walls
      // hold the bed).
      c.plate_level = c.specimen_top - s.oedometer_plate_thickness;
      core::TypeRule rule;
      rule.base_tolerance = -std::numeric_limits<double>::infinity();
      rule.plate_level = c.plate_level;
      rule.y_low = -std::numeric_limits<double>::infinity();
      rule.y_high = std::numeric_limits<double>::infinity();
      core::assignElementTypes(st, rule);
      c.phase = s.load_time > 0.0 ? Phase::kConsolidating : Phase::kLoading;
      break;
    }
    case Procedure::kSeepage:
      std::fill(st.type.begin(), st.type.end(), core::ElementType::kInterior);
      c.phase = s.seepage_rest_time > 0.0 ? Phase::kConsolidating : Phase::kLoading;
      break;
    default:
      std::fill(st.type.begin(), st.type.end(), core::ElementType::kInterior);
      c.phase = s.injection_start > 0.0 ? Phase::kConsolidating : Phase::kInjecting;
      break;
  }
}

// The Love-Weber region (history.h): the interior, a grain layer or more clear of the base
// (whose wall contacts are not pairs), the loading plate and the sides, where the pair
// estimate is unbiased.
void setStressRegion(Simulation& sim) {
  const Scenario& s = sim.scenario;
  const Box b = boxOf(s);
  Controller& c = sim.control;
  if (hasPlate(s.procedure)) {
    // The whole width: the y sides carry less of the vertical load than the interior (their
    // elements are held by a force, not by a wall), so only the whole cross-section's average
    // is the plate's load.
    c.stress_lo = Vec3(0.0, 0.0, 3.0 * s.radius_mean);
    c.stress_hi = Vec3(b.lx, b.ly, c.plate_level - s.radius_mean);
  } else {
    const double m = 2.0 * s.radius_mean;
    c.stress_lo = Vec3(0.0, m, 3.0 * s.radius_mean);
    c.stress_hi = Vec3(b.lx, b.ly - m, c.specimen_top - 2.0 * s.radius_mean);
  }
}

// The elements each procedure follows: sand boiling's strip (centres in the strip's cells), the
// consolidation's gauge (centres between 0.2 and 0.8 of the plate level, clear of the plate and
// the base), the seepage's surface (nothing above them).
void pickFollowedElements(Simulation& sim) {
  const Scenario& s = sim.scenario;
  const core::State& st = sim.state;
  Controller& c = sim.control;
  c.strip.clear();
  c.strip_travel0.clear();
  c.strip_x0.clear();
  c.surface.clear();
  c.gauge.clear();
  c.gauge_z0.clear();
  if (s.procedure == Procedure::kSandBoiling) {
    const core::CellGrid& g = sim.model.fluid.grid;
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
  if (s.procedure == Procedure::kConsolidation) {
    for (std::uint32_t i = 0; i < st.size(); ++i) {
      const double z = st.x[i].z();
      if (z > 0.2 * c.plate_level && z < 0.8 * c.plate_level) {
        c.gauge.push_back(i);
        c.gauge_z0.push_back(z);
      }
    }
  }
  if (s.procedure == Procedure::kSeepage) c.surface = core::surfaceElements(st, sim.model.domain);
}

// The specimen's void ratio and solid volume now, over its cells (latestHistory follows its
// volume from here), and the seepage's critical gradient from the bed's void ratio.
void setReferences(Simulation& sim) {
  const Scenario& s = sim.scenario;
  const core::State& st = sim.state;
  Controller& c = sim.control;
  const core::FluidModel& fm = sim.model.fluid;
  double pv = 0.0, solid = 0.0;
  for (int cell = 0; cell < fm.grid.count(); ++cell) {
    if (!specimenCell(sim, cell)) continue;
    pv += st.fluid.pore_volume[cell];
    solid += fm.grid.cellVolume() - st.fluid.pore_volume[cell];
  }
  c.e0_test = solid > 0.0 ? pv / solid : 0.0;
  c.solid_volume0 = solid;
  c.critical_gradient = 0.0;
  if (s.procedure == Procedure::kSeepage) {
    c.critical_gradient = (s.grain_density / s.water_density - 1.0) / (1.0 + bedVoidRatio(sim));
  }
}

void logGrid(Simulation& sim) {
  const core::CellGrid& g = sim.model.fluid.grid;
  char buf[200];
  std::snprintf(buf, sizeof buf, "water cells: %d x %d x %d, %.3g x %.3g x %.3g mm (%.1f mean radii wide)",
                g.n.x(), g.n.y(), g.n.z(), g.width.x() * 1e3, g.width.y() * 1e3, g.width.z() * 1e3,
                g.width.x() / sim.scenario.radius_mean);
  sim.log.push_back(buf);
}

}  // namespace

void beginTest(Simulation& sim) {
  const Scenario& s = sim.scenario;
  core::State& st = sim.state;
  Controller& c = sim.control;
  c.specimen_top = core::specimenTop(st);
  c.plate_level = c.specimen_top - s.plate_thickness;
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
  assignTypesAndPhase(sim);
  setStressRegion(sim);
  sim.history.rows.clear();
  sim.capped_solves_before += sim.ws.fluid.capped_steps;
  sim.ws = core::Workspace{};
  configureModel(sim);
  checkCellsInGrid(sim);
  pickFollowedElements(sim);
  setTimeDependentLoads(sim);
  core::evaluateForces(sim.model, st, sim.ws, sim.inputs);
  setReferences(sim);
  logGrid(sim);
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
  // A shared run looks at its parts first, and at the whole run only when one joins.
  if (sim.stepper != nullptr) {
    const core::TypeRule rule = typeRule(sim);
    if (!sim.stepper->anyJoinsSides(rule.y_low, rule.y_high)) return;
  }
  wholeState(sim);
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

double firstPhaseTime(const Scenario& s) {
  switch (s.procedure) {
    case Procedure::kCyclicTorsion: return s.consolidation_time;
    case Procedure::kSeepage: return s.seepage_rest_time;
    case Procedure::kConsolidation: return s.load_time;
    default: return s.injection_start;
  }
}

namespace {

// Cyclic torsion in its loading phase has shaken through all of cyclic.cycles.
bool cyclesDone(const Simulation& sim, Phase phase) {
  return sim.scenario.procedure == Procedure::kCyclicTorsion && phase == Phase::kLoading &&
         sim.control.shear_phase >= 2.0 * std::numbers::pi * sim.scenario.cycles - 1e-9;
}

}  // namespace

// The procedure's control after a step (below), for one process or the whole of a shared run.
void controlTheStep(Simulation& sim);

void controlAfterStep(Simulation& sim) {
  const Phase phase = sim.control.phase;
  controlTheStep(sim);
  // A shared run: what the procedure changed (a phase begun, the model, element types) is dealt
  // to the processes anew.
  if (sim.stepper != nullptr && (sim.control.phase != phase || sim.model_version != sim.dealt_version)) {
    wholeState(sim);
    sim.stepper->deal(sim);
  }
}

void controlTheStep(Simulation& sim) {
  joinSides(sim);
  const Scenario& s = sim.scenario;
  Controller& c = sim.control;
  const core::State& st = sim.state;
  // The run's ends are checked every step, and the step that reaches one writes a history row
  // whether or not it falls on the output interval: a run ends at its end time, not at the next
  // row after it.
  const bool packing_timed_out = c.phase == Phase::kPacking && st.time >= s.packing_max_time - 0.5 * s.dt;
  const bool ended = testPhase(c.phase) && (cyclesDone(sim, c.phase) || st.step >= stepsOf(s.end_time, s.dt));
  const bool output = st.step % outputSteps(s) == 0 || packing_timed_out || ended;
  if (output) {
    wholeState(sim);
    divergenceCheck(sim);
    HistoryRow row = latestHistory(sim);
    sim.history.rows.push_back(row);
    if (c.phase == Phase::kPacking) {
      const double ke_per = st.size() ? row.kinetic_energy / st.size() : 0.0;
      double u_max = 0.0;
      for (double u : st.fluid.pressure) u_max = std::max(u_max, std::abs(u));
      const bool settled = ke_per < s.packing_ke_threshold && u_max < s.packing_u_threshold &&
                           st.time >= s.packing_min_time;
      if (settled || packing_timed_out) {
        if (!settled) {
          sim.log.push_back("packing reached packing.max_time before the thresholds (KE per element " +
                            logNumber(ke_per) + " J, max |u| " + logNumber(u_max) + " Pa)");
        }
        finishPacking(sim);
        return;
      }
    }
    if (c.phase == Phase::kLoading && !c.liquefied && row.r_u >= s.liquefied_r_u) {
      c.liquefied = true;
      sim.log.push_back("t = " + logNumber(st.time) + " s: liquefied (r_u = " + logNumber(row.r_u) + ")");
    }
  }
  if (!testPhase(c.phase)) return;
  // Phase ends on step counts (exact, the same for every path through the run).
  if (c.phase == Phase::kConsolidating) {
    if (st.step >= stepsOf(firstPhaseTime(s), s.dt)) {
      wholeState(sim);
      if (s.procedure != Procedure::kSandBoiling) {
        beginLoading(sim);
      } else {
        c.phase = Phase::kInjecting;
        c.phase_start_step = st.step;
        configureModel(sim);
        sim.log.push_back("t = " + logNumber(st.time) + " s: injection begins");
      }
    }
  }
  if (ended) {
    c.phase_before_done = c.phase;
    c.phase = Phase::kDone;
    sim.log.push_back("t = " + logNumber(st.time) + " s: done");
  }
}

bool reopenFinishedRun(Simulation& sim) {
  Controller& c = sim.control;
  const Scenario& s = sim.scenario;
  if (c.phase != Phase::kDone || !testPhase(c.phase_before_done)) return false;
  if (cyclesDone(sim, c.phase_before_done) || sim.state.step >= stepsOf(s.end_time, s.dt)) return false;
  c.phase = c.phase_before_done;
  configureModel(sim);  // the model of that phase, not of the finished run
  sim.log.push_back("t = " + logNumber(sim.state.time) + " s: the finished run goes on to " +
                    logNumber(s.end_time) + " s");
  return true;
}

}  // namespace qs::app
