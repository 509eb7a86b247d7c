// The simulation's make and advance: the one object the headless runner, the window and the
// tests drive (simulation.h). The procedure's control between steps is procedure.cpp, the
// model of each phase configure.cpp, the history rows measure.cpp.
#include "app/sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "app/sim/error.h"
#include "app/sim/internal.h"
#include "core/particles.h"
#include "core/step.h"

namespace qs::app {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

}  // namespace

Box boxOf(const Scenario& s) {
  return {2.0 * s.lattice[0] * s.spacing, 2.0 * s.lattice[1] * s.spacing,
          2.0 * s.lattice[2] * s.spacing};
}

std::string logNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::int64_t stepsOf(double t, double dt) { return static_cast<std::int64_t>(std::llround(t / dt)); }

std::int64_t outputSteps(const Scenario& s) { return stepsIn(s.output_interval, s.dt); }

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
      throw DivergedError("a cell's excess pore pressure is not finite at t = " + logNumber(st.time) + " s");
    }
  }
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
    sim.log.push_back("t = " + logNumber(sim.state.time) + " s: " + describeEdit(sim.applied, sim.live));
    sim.applied = sim.live;
    configureModel(sim);
  }
  if (sim.stepper != nullptr && sim.model_version != sim.dealt_version) {
    wholeState(sim);
    sim.stepper->deal(sim);
  }
  for (std::int64_t k = 0; k < n && sim.control.phase != Phase::kDone; ++k) {
    controlBeforeStep(sim);
    if (sim.stepper != nullptr) {
      sim.stepper->step(sim);
      sim.whole = false;
    } else {
      core::step(sim.model, sim.inputs, sim.state, sim.ws);
    }
    controlAfterStep(sim);
  }
  wholeState(sim);  // for the writers
}

void wholeState(Simulation& sim) {
  if (sim.whole || sim.stepper == nullptr) return;
  sim.stepper->gather(sim);
  sim.whole = true;
}

void checkDivergence(const Simulation& sim) { divergenceCheck(sim); }

std::int64_t cappedSolves(const Simulation& sim) {
  return sim.stepper != nullptr ? sim.stepper->cappedSolves()
                                : sim.capped_solves_before + sim.ws.fluid.capped_steps;
}

bool simulationDone(const Simulation& sim) { return sim.control.phase == Phase::kDone; }

std::int64_t stepsIn(double seconds, double dt) {
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::llround(seconds / dt)));
}

}  // namespace qs::app
