// The step, stage by stage (see stage.h). Velocity Verlet: the first half kick and the drift use
// the forces of the previous evaluation, every force stage then sees the new positions, and the
// second half kick uses the new forces.
#include "core/step.h"

#include <chrono>
#include <exception>

#include "core/boundary.h"
#include "core/contact_force.h"
#include "core/integrate.h"
#include "core/neighbour.h"
#include "core/parallel.h"
#include "core/pore_water.h"

namespace qs::core {

namespace {

class StageTimer {
 public:
  StageTimer(Workspace& ws, Stage s) : ws_(ws), s_(s), t0_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    const auto t1 = std::chrono::steady_clock::now();
    ws_.stage_seconds[static_cast<std::size_t>(s_)] +=
        std::chrono::duration<double>(t1 - t0_).count();
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  Workspace& ws_;
  Stage s_;
  std::chrono::steady_clock::time_point t0_;
};

// The pore-pressure stage as a side task of the contacts (computeContactForces), on one thread:
// the team's first, the process's main thread, so a shared solve's messages (Exchange) go from
// the thread MPI was started on.
struct PressureTask {
  const Model* model;
  State* state;
  Workspace* ws;
  Exchange* exchange;
  double seconds = 0.0;       // its wall time
  std::exception_ptr error;   // what it threw (an exception may not leave the parallel region)

  static void run(void* context) {
    auto& task = *static_cast<PressureTask*>(context);
    const auto t0 = std::chrono::steady_clock::now();
    try {
      updatePorePressure(*task.model, *task.state, *task.ws, 1, task.exchange);
    } catch (...) {
      task.error = std::current_exception();
    }
    task.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

// Every force on every element for the current positions, velocities and springs.
void forceStages(const Model& model, const Inputs& inputs, State& state, Workspace& ws,
                 Exchange* exchange) {
  {
    // Candidate pairs: rebuilt only when a particle has moved half the skin.
    StageTimer t(ws, Stage::kNeighbours);
    updateNeighbours(model, state, ws);
  }
  // With water on two threads or more, the pore-pressure stage (its solve is serial) runs on
  // the first thread while the others start the contacts; on one thread the stages run one
  // after the other, the contacts first (their particles are still in cache from the drift).
  const bool water = model.fluid.enabled;
  const bool beside = water && threadCount(model) > 1;
  const auto pore_volumes = [&] {
    // Exact pore volume of every cell from the sphere-box intersections.
    {
      StageTimer t(ws, Stage::kPoreVolume);
      computePoreVolumes(model, state, ws);
    }
    if (exchange != nullptr) exchange->afterPoreVolumes(model, state, ws);
  };
  if (!beside) {
    // Contact forces and moments (overwrite State::force/torque).
    StageTimer t(ws, Stage::kContacts);
    computeContactForces(model, state, ws);
  } else {
    // The pore volumes; then the contacts and, beside them, the excess pore pressure from water
    // content and pore volume with the Darcy flow between cells. Neither reads what the other
    // writes, and neither result depends on the threads, so the bits are those of one after the
    // other. The contacts' timer keeps the stage's wall time less the pressure stage's.
    pore_volumes();
    PressureTask task{&model, &state, &ws, exchange, 0.0, nullptr};
    {
      StageTimer t(ws, Stage::kContacts);
      computeContactForces(model, state, ws, &PressureTask::run, &task);
    }
    if (task.error) std::rethrow_exception(task.error);
    ws.stage_seconds[static_cast<std::size_t>(Stage::kContacts)] -= task.seconds;
    ws.stage_seconds[static_cast<std::size_t>(Stage::kPorePressure)] += task.seconds;
  }
  if (water && !beside) {
    pore_volumes();
    // Excess pore pressure from water content and pore volume; Darcy flow between cells.
    StageTimer t(ws, Stage::kPorePressure);
    updatePorePressure(model, state, ws, threadCount(model), exchange);
  }
  if (water) {
    // Pressure-gradient force, drag and buoyancy on every element.
    StageTimer t(ws, Stage::kFluidForces);
    addFluidForces(model, state, ws);
  }
  if (!ws.handoff.elements_finished) {
    // Gravity (weight per element type) and prescribed boundary loads.
    StageTimer t(ws, Stage::kBoundaries);
    addGravity(model, state, inputs);
    addBoundaryLoads(model, state, ws, inputs);
  }
}

// One step with its passes folded (step() below times it for the near list's tuner).
void stepFolded(const Model& model, const Inputs& inputs, State& state, Workspace& ws,
                Exchange* exchange) {
  {
    // The drift also packs what the pair pass reads and checks the skin (integrate.h).
    StageTimer t(ws, Stage::kIntegrate);
    kickDrift(model, inputs, state, ws, exchange);
  }
  // (It times its own parts: the messages as kExchange, a rebuild as kNeighbours.)
  if (exchange != nullptr) exchange->afterDrift(model, state, ws);
  // Where the model allows, the last force stage ends each element's step in its own pass
  // (gravity, second half kick: finishElements), so the elements are not read twice more.
  ws.handoff.finish_elements = canFinishElementwise(model);
  ws.handoff.elements_finished = false;
  ws.handoff.inputs = inputs;
  forceStages(model, inputs, state, ws, exchange);
  ws.handoff.finish_elements = false;
  if (ws.handoff.elements_finished) {
    ws.handoff.elements_finished = false;
    ++state.step;
    return;
  }
  {
    StageTimer t(ws, Stage::kIntegrate);
    kick(model, state, inputs, exchange);
  }
}

}  // namespace

void step(const Model& model, const Inputs& inputs, State& state, Workspace& ws) {
  step(model, inputs, state, ws, nullptr);
}

void step(const Model& model, const Inputs& inputs, State& state, Workspace& ws,
          Exchange* exchange) {
  using enum Workspace::NearList;
  ws.near_on = ws.near_list == kAlways || (ws.near_list == kTuned && ws.near_tuner.wanted());
  const auto t0 = std::chrono::steady_clock::now();
  stepFolded(model, inputs, state, ws, exchange);
  if (ws.near_list == kTuned) {
    ws.near_tuner.record(
        ws.near_on, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
}

void step(const Model& model, State& state, Workspace& ws) { step(model, Inputs{}, state, ws); }

void advance(const Model& model, State& state, Workspace& ws, std::int64_t n) {
  for (std::int64_t k = 0; k < n; ++k) step(model, state, ws);
}

void stepByStage(const Model& model, const Inputs& inputs, State& state, Workspace& ws) {
  kickDrift(model, state, inputs);  // the half kick and the drift
  updateNeighbours(model, state, ws);
  computeContactForces(model, state, ws);
  if (model.fluid.enabled) {
    computePoreVolumes(model, state, ws);
    updatePorePressure(model, state, ws);
    addFluidForces(model, state, ws);
  }
  addGravity(model, state, inputs);
  addBoundaryLoads(model, state, ws, inputs);
  kick(model, state, inputs);  // the second half kick
}

void evaluateForces(const Model& model, State& state, Workspace& ws, const Inputs& inputs,
                    Exchange* exchange) {
  ws.handoff = StepHandOff{};  // no drift ran for these positions
  ws.handoff.inputs = inputs;
  forceStages(model, inputs, state, ws, exchange);
  ws.handoff.elements_finished = false;
}

}  // namespace qs::core
