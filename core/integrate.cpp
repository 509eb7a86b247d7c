#include "core/integrate.h"

#include <array>

#include "core/neighbour.h"
#include "core/parallel.h"
#include "core/workspace.h"

namespace qs::core {

namespace {
inline bool isFixed(const Model& model, ElementType t) {
  return model.boundary.fixed[static_cast<int>(t)];
}
// The rigid loading plate's velocity after a half kick h: its momentum-weighted mean velocity
// plus h times the total force over the total mass (serial, in element order: deterministic).
// False when the plate is not rigid or has no elements.
bool rigidPlateVelocity(const Model& model, const State& state, double h, Vec3& v_plate,
                        Exchange* exchange) {
  if (!model.boundary.plate_rigid) return false;
  Vec3 p = Vec3::Zero(), f = Vec3::Zero();
  double m = 0.0;
  if (exchange != nullptr) {
    exchange->plateSums(state, p, f, m);
  } else {
    plateSums(state, p, f, m);
  }
  if (!(m > 0.0)) return false;
  v_plate = (p + h * f) / m;
  return true;
}

// The weight multiplier of each element type this step (boundary.h, weightFactor).
using TypeWeights = std::array<double, kElementTypeCount>;
TypeWeights typeWeights(const Model& model, const Inputs& inputs) {
  TypeWeights w{};
  for (int t = 0; t < kElementTypeCount; ++t) {
    w[t] = weightFactor(model.boundary, inputs, static_cast<ElementType>(t));
  }
  return w;
}

// Element i's weight (gravity scaled for its type), added to its force.
inline void addWeight(const Model& model, const TypeWeights& weights, State& state, std::size_t i) {
  const double factor = weights[static_cast<int>(state.type[i])];
  state.force[i] += (state.mass[i] * factor) * model.gravity;
}

// The half kick of element i: its own force, or the plate's velocity for a rigid plate's element.
inline void halfKick(const Model& model, const Inputs& inputs, State& state, std::size_t i,
                     double h, bool rigid, const Vec3& v_plate) {
  if (rigid && state.type[i] == ElementType::kLoadingPlate) {
    state.v[i] = v_plate;
  } else {
    state.v[i] += (h / state.mass[i]) * state.force[i];
    state.w[i] += (h / state.inertia[i]) * state.torque[i];
  }
  holdPrescribedMotion(model.boundary, inputs, state.type[i], state.v[i], state.w[i]);
}

// The drift of every element, and (with `prepare`) what the force stages would otherwise read
// the particles again for, element by element while its new position and velocity are at hand:
// the pair pass's partner records and whether it has moved half the skin since the candidate
// list was built (as needsRebuild decides it).
template <bool kPrepare>
void driftElements(const Model& model, const Inputs& inputs, State& state, Workspace* ws,
                   Exchange* exchange) {
  const double h = 0.5 * model.dt;
  const double dt = model.dt;
  const std::size_t n = state.size();
  Vec3 v_plate = Vec3::Zero();
  const bool rigid = rigidPlateVelocity(model, state, h, v_plate, exchange);
  const bool listed = hasCandidateList(state);
  const std::vector<Vec3>& x_ref = state.contacts.x_ref;
  const HalfSkin half_skin(model);
  PackedPosition* pp = nullptr;
  PackedMotion* pm = nullptr;
  bool near = false;  // check the near list's gap as well
  const Vec3* x_near = nullptr;
  const NearHalfGap near_half(kPrepare ? ws->near_gap : 0.0);
  if constexpr (kPrepare) {
    ws->packed_position.resize(n);
    ws->packed_motion.resize(n);
    pp = ws->packed_position.data();
    pm = ws->packed_motion.data();
    near = ws->near_on && ws->near_ready && ws->x_near.size() == n;
    x_near = ws->x_near.data();
  }
  // Element i's drift; sets bit kSkin of `exceeded` (the calling thread's copy) if it left its
  // skin, bit kNear if it left its near gap.
  constexpr int kSkin = 1, kNear = 2;
  const auto drift = [&](std::size_t i, int& exceeded) {
    if (isFixed(model, state.type[i])) {
      state.v[i].setZero();
      state.w[i].setZero();
    } else {
      halfKick(model, inputs, state, i, h, rigid, v_plate);
      const Vec3 dx = dt * state.v[i];
      state.x[i] += dx;
      state.travel[i] += dx;
      wrapPosition(model.domain, state.x[i]);
    }
    if constexpr (kPrepare) {
      const Vec3& x = state.x[i];
      packPartner(pp, pm, i, x, state.radius[i], state.v[i], state.mass[i], state.w[i]);
      if (listed && half_skin.exceeded(x, x_ref[i])) exceeded |= kSkin;
      if (near && near_half.exceeded(x, x_near[i])) exceeded |= kNear;
    }
  };
  int moved = 0;
  if constexpr (kPrepare) {
    // Dealt in blocks (BlockDealer): a core the machine slows for a while is relieved by the
    // other instead of holding up the step at the region's end.
    const int n_blocks = particleBlocks(n);
    BlockDealer& blocks = ws->drift_blocks;
    blocks.reset(n_blocks);
#pragma omp parallel num_threads(threadCount(model)) reduction(| : moved)
    blocks.run([&](int b) {
      const std::size_t end = blockBegin(n, n_blocks, b + 1);
      for (std::size_t i = blockBegin(n, n_blocks, b); i < end; ++i) drift(i, moved);
    });
  } else {
#pragma omp parallel for schedule(static) num_threads(threadCount(model)) reduction(| : moved)
    for (std::size_t i = 0; i < n; ++i) drift(i, moved);
  }
  state.time = static_cast<double>(state.step + 1) * dt;
  if constexpr (kPrepare) {
    ws->handoff.partners_packed = true;
    ws->handoff.skin_checked = true;
    ws->handoff.skin_exceeded = !listed || (moved & kSkin) != 0;
    ws->handoff.near_checked = near;
    ws->handoff.near_exceeded = (moved & kNear) != 0;
  }
}

}  // namespace

void plateSums(const State& state, Vec3& momentum, Vec3& force, double& mass) {
  momentum = Vec3::Zero(), force = Vec3::Zero();
  mass = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    if (state.type[i] != ElementType::kLoadingPlate) continue;
    momentum += state.mass[i] * state.v[i];
    force += state.force[i];
    mass += state.mass[i];
  }
}

void kickDrift(const Model& model, State& state, const Inputs& inputs) {
  driftElements<false>(model, inputs, state, nullptr, nullptr);
}

void kickDrift(const Model& model, const Inputs& inputs, State& state, Workspace& ws,
               Exchange* exchange) {
  driftElements<true>(model, inputs, state, &ws, exchange);
}

void kick(const Model& model, State& state, const Inputs& inputs, Exchange* exchange) {
  const double h = 0.5 * model.dt;
  const std::size_t n = state.size();
  Vec3 v_plate = Vec3::Zero();
  const bool rigid = rigidPlateVelocity(model, state, h, v_plate, exchange);
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    if (isFixed(model, state.type[i])) continue;
    halfKick(model, inputs, state, i, h, rigid, v_plate);
  }
  ++state.step;
}

bool canFinishElementwise(const Model& model) {
  const BoundaryModel& b = model.boundary;
  return !b.plate_rigid && !hasBoundaryLoads(b);
}

void finishElements(const Model& model, const Inputs& inputs, State& state, std::size_t begin,
                    std::size_t end) {
  const double h = 0.5 * model.dt;
  const TypeWeights weights = typeWeights(model, inputs);
  for (std::size_t i = begin; i < end; ++i) {
    addWeight(model, weights, state, i);
    if (isFixed(model, state.type[i])) continue;
    halfKick(model, inputs, state, i, h, false, Vec3::Zero());
  }
}

void addGravity(const Model& model, State& state, const Inputs& inputs) {
  const std::size_t n = state.size();
  const TypeWeights weights = typeWeights(model, inputs);
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) addWeight(model, weights, state, i);
}

}  // namespace qs::core
