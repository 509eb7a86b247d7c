// The Model of each phase (configureModel): the region, the contact law, the walls, the water
// with its faces and sources, and the boundary conditions per element type.
#include "app/sim/internal.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "app/sim/error.h"
#include "app/sim/internal.h"
#include "core/contact_law.h"
#include "core/time_step.h"

namespace qs::app {

// The test grid: cells over [0,Lx] x [0,Ly] x [0, h]; water.cells' z of 0: cells about
// kCellRadii mean radii high.
core::CellGrid testGrid(const Scenario& s, double h) {
  const Box b = boxOf(s);
  const int nz = s.cells[2] > 0 ? s.cells[2] : defaultCellCount(h, s.radius_mean);
  core::CellGrid g;
  g.origin = Vec3::Zero();
  g.n = core::Vec3i(s.cells[0], s.cells[1], nz);
  g.width = Vec3(b.lx / s.cells[0], b.ly / s.cells[1], h / nz);
  g.periodic = {true, false, false};
  return g;
}

// The packing grid: cells about kCellRadii mean radii wide whatever the test's (so that the
// packed specimen does not depend on water.cells, and a study of the test's cell size starts
// from the same specimens), z cells of the x width up to the lattice top.
core::CellGrid packingGrid(const Scenario& s) {
  const Box b = boxOf(s);
  core::CellGrid g;
  g.origin = Vec3::Zero();
  const int nx = defaultCellCount(b.lx, s.radius_mean);
  const int ny = defaultCellCount(b.ly, s.radius_mean);
  const double w = b.lx / nx;
  // One cell of clear water above the highest placed element, so that the drained top face is
  // not right at the grains (a steep gradient there would lift the top layer).
  const int nz = std::max(1, static_cast<int>(std::ceil(b.lattice_top / w))) + 1;
  g.n = core::Vec3i(nx, ny, nz);
  g.width = Vec3(w, b.ly / ny, w);
  g.periodic = {true, false, false};
  return g;
}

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
    case FaceSpec::Kind::kSeepageRamp: break;  // seepageRamp makes it (it needs the grid)
  }
  for (const auto& [t, v] : spec.history) {
    f.times.push_back(t);
    f.values.push_back(v);
  }
  return f;
}

// Does the water pass through this face (its pressure is fixed), or does it stop there?
bool passesWater(const FaceSpec& spec) {
  return spec.kind == FaceSpec::Kind::kDrained || spec.kind == FaceSpec::Kind::kPressure ||
         spec.kind == FaceSpec::Kind::kSeepageRamp;
}

// The seepage's base: its excess pressure rises linearly from 0 when the rest ends to the head
// of seepage.final_gradient over the grid's height (u = i gamma_w H) ramp_time later.
core::FaceBoundary seepageRamp(const Simulation& sim, const core::CellGrid& grid) {
  const Scenario& s = sim.scenario;
  const double t0 = static_cast<double>(stepsOf(s.seepage_rest_time, s.dt)) * s.dt;
  const double height = grid.n.z() * grid.width.z();
  const double gamma_w = s.water_density * kGravity;
  core::FaceBoundary f;
  f.condition = core::FaceCondition::kPressureHistory;
  f.times = {t0, t0 + s.seepage_ramp_time};
  f.values = {0.0, s.seepage_final_gradient * gamma_w * height};
  return f;
}

// The rigid loading plate's vertical travel since the test began (that of its first element;
// they all move together), m. 0 without a plate.
double plateTravel(const core::State& st) {
  for (std::size_t i = 0; i < st.size(); ++i) {
    if (st.type[i] == core::ElementType::kLoadingPlate) return st.travel[i].z();
  }
  return 0.0;
}

void configureModel(Simulation& sim) {
  const Scenario& s = sim.scenario;
  const Box b = boxOf(s);
  const Controller& c = sim.control;
  core::Model& m = sim.model;
  m = core::Model{};
  m.n_threads = s.threads;
  m.dt = s.dt;
  m.gravity = Vec3(0.0, 0.0, -kGravity);
  m.skin = 0.2 * s.radius_mean;
  // Region: periodic x; y and z bounded with room for the sides to move and elements to rise.
  m.domain.lo = Vec3(0.0, -2.0 * s.spacing, 0.0 - s.spacing);
  m.domain.hi = Vec3(b.lx, b.ly + 2.0 * s.spacing, packingGrid(s).n.z() * packingGrid(s).width.z() + 4.0 * s.spacing);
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
  // The packing keeps its own constant permeability (packing.permeability) and the carried
  // water, so that a cached specimen does not depend on which test packed it.
  f.kozeny_carman = c.phase != Phase::kPacking && s.kozeny_carman > 0;
  f.scheme = s.implicit ? core::FluidModel::Scheme::kImplicit : core::FluidModel::Scheme::kExplicit;
  f.grain_advection = c.phase == Phase::kPacking || s.grain_advection > 0;
  for (auto& face : f.faces) face = core::FaceBoundary{};
  if (c.phase == Phase::kPacking) {
    f.enabled = s.packing_water;
    f.grid = packingGrid(s);
    f.bulk_modulus = s.packing_bulk_modulus;
    f.permeability = Vec3::Constant(s.packing_permeability);
    f.faces[5].condition = core::FaceCondition::kDrained;
  } else {
    // The oedometer's plate drained at its top is a porous stone that drains freely: the
    // water's grid ends at the soil's top (the plate level), drained there, and the plate's
    // elements are not in the water. (Through the plate's cells at the soil's K the water would
    // meet a layer as thick as the plate that the laboratory's stone does not have, and the
    // soil would consolidate as if drained through an extra quarter of its height.) Elsewhere
    // the grid reaches half a radius above the specimen.
    const bool free_draining_plate =
        s.procedure == Procedure::kConsolidation && passesWater(s.faces_test[3]);
    f.grid = testGrid(s, free_draining_plate ? c.plate_level : c.specimen_top + 0.5 * s.radius_mean);
    if (free_draining_plate) {
      f.dry_types = static_cast<std::uint8_t>(1u << static_cast<int>(core::ElementType::kLoadingPlate));
    }
    f.bulk_modulus = sim.live.bulk_modulus;
    f.solver_tolerance = s.solver_tolerance;
    f.solver_max_iterations = s.solver_max_iterations;
    f.permeability = Vec3(sim.live.permeability[0], sim.live.permeability[1],
                          sim.live.permeability[2]);
    // Each face as the scenario gives it for this phase ([faces]).
    const FaceSet& faces = phaseFaces(s, c.phase);
    for (int i = 0; i < 4; ++i) {
      f.faces[kFaceIndex[i]] = faces[i].kind == FaceSpec::Kind::kSeepageRamp
                                   ? seepageRamp(sim, f.grid)
                                   : coreFace(faces[i]);
    }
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
  if (s.procedure == Procedure::kConsolidation && testPhase(c.phase)) {
    // The oedometer's loading plate: a rigid raft of the top grains, inside the grid's drained
    // top cells (the water leaves through it as through a porous platen), its weight raised for
    // the vertical stress (Inputs::plate_weight_factor); the rigid walls confine the bed.
    bm.plate_area = b.lx * b.ly;
    bm.plate_projected_area = core::projectedArea(sim.state, core::ElementType::kLoadingPlate);
    bm.plate_rigid = true;
  }

  const double limit = core::stableTimeStep(m.contact, sim.state.radius, sim.state.mass);
  if (s.dt > limit) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%s: key 'time.dt' = %.6g: expected at most the stable limit %.6g s",
                  s.source.c_str(), s.dt, limit);
    throw InputError(buf);
  }
  // A change of the grid invalidates the pore-water scratch; any change the contact law's.
  sim.capped_solves_before += sim.ws.fluid.capped_steps;
  sim.ws.fluid = core::FluidWorkspace{};
  ++sim.model_version;  // a shared run deals it anew (Stepper)
}

}  // namespace qs::app
