// The hand-over points of a run shared among processes (dist/subdomain.h), for the step
// (step.h) and the integrator (integrate.h).
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec.h"

namespace qs::core {

struct Model;
struct State;
struct Workspace;
struct FluidWorkspace;
struct FluidState;
class ExactSum;

// A run shared among processes (dist/subdomain.h): each holds the elements of its subdomain and
// copies of the elements of the others within reach of its own. The step hands over to it where
// one process's elements need another's; without one (nullptr) the process holds every element.
class Exchange {
 public:
  virtual ~Exchange() = default;
  // After the drift, before the force stages: bring the copies to their new positions and
  // velocities, decide for every process alike whether the candidate list is rebuilt, and if so
  // rebuild it (the elements a process holds change with it). Leaves StepHandOff::skin_checked
  // set with skin_exceeded clear, and partners_packed true only where every record is current.
  virtual void afterDrift(const Model& model, State& state, Workspace& ws) = 0;
  // After the pore volumes, before the pressure: each process's sums are exact only for the
  // cells it owns (it holds every sphere overlapping them); make those of the cells near its
  // own, which its stages read, the owners'.
  virtual void afterPoreVolumes(const Model& model, State& state, Workspace& ws) = 0;
  // The rigid loading plate's momentum, force and mass, summed over its elements in element
  // order (integrate.cpp: plateSums), over every process's elements.
  virtual void plateSums(const State& state, Vec3& momentum, Vec3& force, double& mass) = 0;

  // The implicit pressure solve shared (pore_pressure.cpp: solvePressure). Each process solves
  // the cells of its tiles of cells (fw.tiles), in the solve's order (solveOrder); every tile is
  // one process's.
  virtual const std::vector<std::int32_t>& solveTiles() const = 0;
  // v (and u, where not null, in the same message) at the cells of colour `colour`'s tiles
  // (every colour's: kAllColours) next to another process's tiles (through a face), to it and
  // from it: after each colour of the sweeps.
  static constexpr int kAllColours = -1;
  virtual void shareSolveBorder(double* v, double* u, int colour) = 0;
  // Every process's s added to s, and the largest m; the same on every process.
  virtual void sumSolve(ExactSum& s, double& m) = 0;
  // The water, pressure and face flows of the cells near this process's, from the processes
  // that solved them (after the step's flows).
  virtual void shareWater(FluidState& fs) = 0;
};

}  // namespace qs::core
