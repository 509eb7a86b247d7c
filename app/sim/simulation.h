// Simulation: the one object the headless `run`, the window and the tests all drive. It holds the
// scenario it was made from, the engine's Model/State/Workspace, the procedure controller (which
// phase is running, what the loading plate is doing), the live parameters the window may edit
// between steps, and the time history recorded at every output interval.
//
// Data flows one way: Scenario -> makeSimulation (Model, State) -> advanceSimulation (core::step
// plus the procedure's control between steps) -> history rows -> writers. advanceSimulation is
// the SAME function for the headless runner and the window, so frame k is the same state
// whichever path made it. Nothing in here writes files; the writers (history_writer.h,
// vtk_writer.h, checkpoint.h) take a Simulation.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "app/sim/history.h"
#include "app/sim/live.h"
#include "app/sim/scenario.h"
#include "core/inputs.h"
#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::app {

// The phases a scenario goes through, in order. Packing ends on the kinetic-energy and
// excess-pressure thresholds (then the packing scenario is done); cyclic torsion consolidates
// under P_c and the vertical stress (drained), then loads undrained; sand boiling rests, then
// injects; seepage rests, then loads by raising the base's pressure; the oedometer seats its
// plate (kConsolidating), then loads by the step. kDone: the scenario's end time or end
// condition was reached.
enum class Phase : int {
  kPacking = 0,
  kConsolidating = 1,
  kLoading = 2,
  kInjecting = 3,
  kDone = 4,
};

// The procedure controller's state: everything beyond core::State that a resumed run needs to
// continue bit for bit (saved in the checkpoint).
struct Controller {
  Phase phase = Phase::kPacking;
  Phase phase_before_done = Phase::kPacking;  // the phase the run ended in (to extend it)
  std::int64_t phase_start_step = 0;  // step the current phase began
  double shear_phase = 0.0;       // accumulated phase of the cyclic displacement, rad
  double shear_displacement = 0.0;  // prescribed x displacement of the loading plate so far, m
  // r_u = (u - u0) / sigma_v0 (the laboratory's convention): u0 the mean excess pore pressure
  // when loading began, sigma_v0 the applied vertical effective stress then (the plate's
  // vertical stress less u0), Pa.
  double u0 = 0.0;
  double sigma_v0 = 0.0;
  double sigma_v0_measured = 0.0;  // the Love-Weber sigma'_v when loading began, Pa
  double void_ratio0 = 0.0;       // specimen void ratio when loading began, -
  // The specimen's void ratio is e0_test + (its volume change) / solid_volume0 (latestHistory):
  // its void ratio over the specimen cells when the test began, and their solid volume, m^3.
  double e0_test = 0.0;
  double solid_volume0 = 0.0;
  // Seepage: i_c = (G_s - 1)/(1 + e) of the bed over the grid when the test began (e over the
  // grid's whole height, the height the gradient is taken over, so that i = i_c is exactly the
  // head whose seepage force carries the grains' buoyant weight), -.
  double critical_gradient = 0.0;
  double specimen_top = 0.0;      // top of the packed specimen (highest z + r), m
  double plate_level = 0.0;       // z above which centres belong to the loading plate, m
  // Per element: its travel along its face's outward axis when that face last closed (from
  // there it moves the water's boundary: core::BoundaryModel::water_boundary_reference), m.
  std::vector<double> water_boundary_reference;
  // Per element: its outward travel when it joined a side's elements (0 for those assigned the
  // side when the test began; core::joinSides), m. The specimen's volume counts from there.
  std::vector<double> side_entry;
  core::Vec3 stress_lo = core::Vec3::Zero();  // Love-Weber averaging region, m
  core::Vec3 stress_hi = core::Vec3::Zero();
  bool liquefied = false;         // r_u has reached the liquefaction threshold
  // The oedometer's strain gauge, as local gauges on a laboratory specimen: the elements whose
  // centres lay between a fifth and four fifths of the plate level when the test began, and
  // their heights then, m. The strain is the slope of their vertical displacement against that
  // height (least squares): the skeleton's, clear of the base and of the bedding under the plate.
  std::vector<std::uint32_t> gauge;
  std::vector<double> gauge_z0;
  // Seepage: the elements at the bed's surface when the test began (core::surfaceElements).
  std::vector<std::uint32_t> surface;
  std::vector<std::uint32_t> strip;      // sand boiling: elements whose centres lie in the strip
  std::vector<core::Vec3> strip_travel0; // their unwrapped displacement when the test began, m
  std::vector<core::Vec3> strip_x0;      // their positions when the test began, m
};


struct Simulation;

// Where the steps run when the run is shared among processes (app/cli/shared_run.h, over
// dist/subdomain.h): each process holds a part of the elements and steps it; sim.state is the
// whole run only when the procedure or a writer reads it (wholeState). Between, sim.state keeps
// the time and step count, and the element types, masses and radii, which only the procedure
// changes. Every process runs the same procedure on the same whole state, so all decide alike.
class Stepper {
 public:
  virtual ~Stepper() = default;
  // One core::step of sim.inputs on this process's part; sim.state.time and step follow.
  virtual void step(Simulation& sim) = 0;
  // The whole state into sim.state, and into sim.ws what the measures read of a force
  // evaluation (the touching pairs and their forces, the spheres' pieces in the cells).
  virtual void gather(Simulation& sim) = 0;
  // sim.state (whole) or sim.model was changed by the procedure: the elements dealt anew.
  virtual void deal(Simulation& sim) = 0;
  // Whether an interior element of any process lies below y_low or above y_high, where
  // core::joinSides makes it a side element.
  virtual bool anyJoinsSides(double y_low, double y_high) = 0;
  // The steps whose pressure solve stopped at its most iterations short of the tolerance
  // (core::FluidWorkspace::capped_steps), over every part this run was dealt as.
  virtual std::int64_t cappedSolves() const = 0;
};

struct Simulation {
  Scenario scenario;       // as resolved (every key has its value)
  core::Model model;       // the current phase's model (the phase switch replaces parts)
  core::Inputs inputs;     // the loads of the coming step (set by the procedure before each)
  core::State state;
  core::Workspace ws;
  Controller control;
  LiveParameters live;     // edited by the window; applied before the next step
  LiveParameters applied;  // what the model currently holds (to detect edits)
  History history;         // one row per output interval
  std::vector<std::string> log;  // phase changes and parameter edits, for the window and stderr

  // Set when the packing has just finished inside a scenario that goes on to a test: the packed
  // specimen (State at that step) for the runner to cache, and the packing's history rows.
  bool packed_pending = false;
  core::State packed;
  History packing_history;

  // A run shared among processes (not owned; null: this process runs it all), whether sim.state
  // is the whole run now, and configureModel's count (a new model is dealt to the processes).
  Stepper* stepper = nullptr;
  bool whole = true;
  std::int64_t model_version = 0;
  std::int64_t dealt_version = -1;  // the model_version the stepper last dealt (it sets it)
  // One process: the capped solves (cappedSolves) of the water's workspaces before this one.
  std::int64_t capped_solves_before = 0;
};

// Makes sim.state the whole run (Stepper::gather) if it is not.
void wholeState(Simulation& sim);
// The steps so far whose pressure solve stopped at its most iterations short of the tolerance:
// the stepper's count, or this process's workspace's.
std::int64_t cappedSolves(const Simulation& sim);

// Rebuilds the Model from the scenario, the controller's phase, the live parameters and the
// element types in the state. A pure function of those, so a resumed run gets the same Model.
void configureModel(Simulation& sim);

// Builds the Model and State of a scenario. Without `packed`: from its start, the grains placed
// on the lattice and the packing as the kPacking phase; a test scenario goes on to its test when
// the packing ends (and sets packed_pending for the runner to cache the packed specimen). With
// `packed` (a specimen the same packing made: io/specimen_cache.h's openSimulation finds it), a
// test scenario begins its test from it. Throws InputError for a scenario the engine refuses
// (e.g. a time step above the stable limit).
Simulation makeSimulation(const Scenario& scenario, const core::State* packed = nullptr);

// n steps: applies live edits, steps, runs the procedure control between steps, appends a
// history row at every output interval and checks for divergence there (throws DivergedError,
// with the state as it was at the last good row still on disk if the runner wrote one).
// Stops early when the scenario is done.
void advanceSimulation(Simulation& sim, std::int64_t n);

// Throws DivergedError saying what diverged when an element's position or velocity is not
// finite, an element has left the region on a bounded axis, or a cell pressure is not finite.
// advanceSimulation calls it at every output row; the runner calls it before each checkpoint.
void checkDivergence(const Simulation& sim);

// Whole steps of dt in an interval of `seconds` (at least one): output rows, checkpoints, VTK
// and film frames all count their intervals this way.
std::int64_t stepsIn(double seconds, double dt);

// True when the scenario has reached its end (end time or the packing's end condition).
// A run resumed from the checkpoint of a finished run under a later time.end_time (or, for
// cyclic torsion, more cyclic.cycles) goes on in the phase it ended in; true if it did.
bool reopenFinishedRun(Simulation& sim);
bool simulationDone(const Simulation& sim);

// The quantities of the current state (computed now, not taken from the buffer).
HistoryRow latestHistory(const Simulation& sim);

// One line saying what is happening: "packing", "consolidating", "loading", "liquefied",
// "boiling", "done".
std::string phaseCaption(const Simulation& sim);

// The section whose elements' displacement vectors are drawn (seed Fig. 11): the box of the
// scenario's strip cells (sand boiling), else the middle layer of cells across y, m.
void sectionBox(const Simulation& sim, core::Vec3& lo, core::Vec3& hi);

// Excess pore pressure (Pa) and void ratio (-) of a cell given 1-based (j,k,l), for probes and
// the window's inspector. Returns false when the cell is outside the grid.
bool cellValues(const Simulation& sim, int j, int k, int l, double& u, double& e);

}  // namespace qs::app
