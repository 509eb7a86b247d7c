// Internal to app/sim: the pieces the procedure, the model set-up, the measurements and the
// simulation's make/advance share (simulation.cpp, procedure.cpp, configure.cpp,
// measure.cpp). Not for use outside app/sim.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "app/sim/simulation.h"
#include "core/procedure.h"

namespace qs::app {

using core::Vec3;

constexpr double kGravity = 9.81;  // |g|, m/s^2

// Geometry of the packing region (fixed by the scenario).
struct Box {
  double lx, ly, lattice_top;
};
Box boxOf(const Scenario& s);

// A number for the log and the messages: six significant digits, no trailing zeros
// ("0.162", "1.2e-11", "18462.5"), where std::to_string writes "0.162000" and "0.000000".
std::string logNumber(double v);

// Whole steps of dt in t (rounded), for phase ends.
std::int64_t stepsOf(double t, double dt);
// Steps between output rows.
std::int64_t outputSteps(const Scenario& s);

inline bool testPhase(Phase p) { return p != Phase::kPacking; }

// The test grid: water.cells over [0,Lx] x [0,Ly] x [0, h]; the packing grid: cells about
// kCellRadii mean radii wide whatever the test's, up to one cell above the placed grid.
core::CellGrid testGrid(const Scenario& s, double h);
core::CellGrid packingGrid(const Scenario& s);

// The element types of cyclic torsion (seed Fig. 7): the base, the plate above its level, the
// sides within cyclic.side_thickness of y = 0 and y = L_y.
core::TypeRule typeRule(const Simulation& sim);

// The grid face of each named face (scenario.h, kFaceNames): -y, +y, -z, +z.
constexpr std::array<int, 4> kFaceIndex = {2, 3, 4, 5};

// The faces of a test phase: the first phase's (consolidation, or the rest before injection),
// then the test's.
const FaceSet& phaseFaces(const Scenario& s, Phase p);
core::FaceBoundary coreFace(const FaceSpec& spec);
// Does the water pass through this face (its pressure is fixed), or does it stop there?
bool passesWater(const FaceSpec& spec);
// The rigid loading plate's vertical travel since the test began (that of its first element;
// they all move together), m. 0 without a plate.
double plateTravel(const core::State& st);

// The seepage's base pressure ramp as a face of the grid (configure.cpp).
core::FaceBoundary seepageRamp(const Simulation& sim, const core::CellGrid& grid);

// Throws InputError naming water.cells when the test's cells are narrower than a grain, or the
// key of a cell the scenario names outside them (the z cells may follow from the specimen's top).
void checkCellsInGrid(const Simulation& sim);

// The bed's void ratio over the whole grid (the grains' volume against the grid's), -.
double bedVoidRatio(const Simulation& sim);

// How long the test's first phase lasts (cyclic torsion's consolidation, the rest before the
// injection or the seepage, the oedometer's seating), s.
double firstPhaseTime(const Scenario& s);

// Cells that hold the specimen (measure.cpp explains the sets).
bool specimenCell(const Simulation& sim, int c);

// The procedure (procedure.cpp): the test's start from the packed specimen, the packing's end,
// and the control between steps.
void beginTest(Simulation& sim);
void finishPacking(Simulation& sim);
void controlBeforeStep(Simulation& sim);
void controlAfterStep(Simulation& sim);
// The loads of the coming step that depend on time: the confining pressure and the plate's
// weight, ramped up over the first half of consolidation (core::Inputs).
void setTimeDependentLoads(Simulation& sim);

// Throws DivergedError saying what diverged (simulation.cpp).
void divergenceCheck(const Simulation& sim);

}  // namespace qs::app
