#include "core/integrate.h"

#include "core/parallel.h"

namespace qs::core {

namespace {
inline bool isFixed(const Model& model, ElementType t) {
  return model.boundary.fixed[static_cast<int>(t)];
}
}  // namespace

void kickDrift(const Model& model, State& state) {
  const double h = 0.5 * model.dt;
  const double dt = model.dt;
  const std::size_t n = state.size();
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    if (isFixed(model, state.type[i])) {
      state.v[i].setZero();
      state.w[i].setZero();
      continue;
    }
    state.v[i] += (h / state.mass[i]) * state.force[i];
    state.w[i] += (h / state.inertia[i]) * state.torque[i];
    holdPrescribedMotion(model.boundary, state.type[i], state.v[i], state.w[i]);
    const Vec3 dx = dt * state.v[i];
    state.x[i] += dx;
    state.travel[i] += dx;
    wrapPosition(model.domain, state.x[i]);
  }
  state.time = static_cast<double>(state.step + 1) * dt;
}

void kick(const Model& model, State& state) {
  const double h = 0.5 * model.dt;
  const std::size_t n = state.size();
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    if (isFixed(model, state.type[i])) continue;
    state.v[i] += (h / state.mass[i]) * state.force[i];
    state.w[i] += (h / state.inertia[i]) * state.torque[i];
    holdPrescribedMotion(model.boundary, state.type[i], state.v[i], state.w[i]);
  }
  ++state.step;
}

void addGravity(const Model& model, State& state) {
  const std::size_t n = state.size();
#pragma omp parallel for schedule(static) num_threads(threadCount(model))
  for (std::size_t i = 0; i < n; ++i) {
    const double factor = model.boundary.weight_factor[static_cast<int>(state.type[i])];
    state.force[i] += (state.mass[i] * factor) * model.gravity;
  }
}

}  // namespace qs::core
