// Velocity Verlet against exact solutions: free fall under constant gravity, and a fixed-type
// element that must not move.
#include "core/integrate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

// Velocity Verlet is exact for constant acceleration: x_{n+1} = x_n + dt v_n + dt^2/2 g and
// v_{n+1} = v_n + dt g reproduce x0 + v0 t + g t^2/2 with no truncation error. What is left is
// rounding: each step adds at most a few ulps of |x| and |v|, so after N steps the error is
// bounded by ~N * eps * scale. kRoundingUlps is the per-step allowance (a drift, a half kick,
// a wrap test: 4 roundings, doubled).
constexpr double kRoundingUlps = 8.0;

TEST(Integrate, FreeFallMatchesHalfGTSquared) {
  test::Scene s;
  // A big sphere in a 1.5 m box: the neighbour cell grid (cells of 2 r + skin) spans the domain.
  s.model.domain.lo = Vec3(-0.5, -0.5, 0.0);
  s.model.domain.hi = Vec3(1.0, 0.5, 1.5);
  s.model.gravity = Vec3(0.3, -0.2, -9.81);
  s.model.dt = 1.0e-4;
  s.model.n_threads = 1;
  const Vec3 x0(0.1, 0.2, 1.0);
  const Vec3 v0(0.5, -0.25, 2.0);
  addParticle(s.state, x0, 0.05, test::kQuartzDensity);
  s.state.v[0] = v0;
  test::finish(s);

  constexpr std::int64_t kSteps = 5000;  // 0.5 s: falls ~1.2 m
  double max_err_x = 0.0;
  double max_err_v = 0.0;
  for (std::int64_t k = 1; k <= kSteps; ++k) {
    step(s.model, s.state, s.ws);
    const double t = k * s.model.dt;
    const Vec3 x = x0 + v0 * t + 0.5 * s.model.gravity * t * t;
    const Vec3 v = v0 + s.model.gravity * t;
    max_err_x = std::max(max_err_x, (s.state.x[0] - x).lpNorm<Eigen::Infinity>());
    max_err_v = std::max(max_err_v, (s.state.v[0] - v).lpNorm<Eigen::Infinity>());
  }
  const double eps = std::numeric_limits<double>::epsilon();
  const double x_scale = 2.0;   // m: |x| stays below this
  const double v_scale = 10.0;  // m/s: |v| stays below this
  EXPECT_LT(max_err_x, kRoundingUlps * kSteps * eps * x_scale);
  EXPECT_LT(max_err_v, kRoundingUlps * kSteps * eps * v_scale);
  // The error is rounding, not a truncation term: a first-order scheme (symplectic Euler)
  // would put x off by g*t*dt/2 ~ 2.5e-4 m, seven decades above this bound (~2e-11 m).
  EXPECT_DOUBLE_EQ(s.state.time, kSteps * s.model.dt);
  EXPECT_EQ(s.state.step, kSteps);
  // Unwrapped travel equals the displacement on a bounded box.
  EXPECT_LT((s.state.travel[0] - (s.state.x[0] - x0)).lpNorm<Eigen::Infinity>(),
            kRoundingUlps * kSteps * eps * x_scale);
}

TEST(Integrate, SpinAndRestAreKeptWithoutForces) {
  // No contacts and no gravity: the state must not change by a single bit.
  test::Scene s;
  s.model.gravity = Vec3::Zero();
  s.model.n_threads = 1;
  s.model.domain.hi = Vec3::Constant(0.02);
  addParticle(s.state, Vec3(0.01, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
  s.state.w[0] = Vec3(1.0, -2.0, 3.0);
  test::finish(s);
  advance(s.model, s.state, s.ws, 100);
  EXPECT_EQ(s.state.w[0], Vec3(1.0, -2.0, 3.0));
  EXPECT_EQ(s.state.x[0], Vec3(0.01, 0.01, 0.01));
}

TEST(Integrate, FixedTypeDoesNotMove) {
  test::Scene s;
  s.model.n_threads = 1;
  s.model.boundary.fixed[static_cast<int>(ElementType::kBasePlate)] = true;
  s.model.domain.hi = Vec3::Constant(0.02);
  addParticle(s.state, Vec3(0.01, 0.01, 0.01), 1.0e-3, test::kQuartzDensity,
              ElementType::kBasePlate);
  addParticle(s.state, Vec3(0.005, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
  s.state.v[0] = Vec3(1.0, 0.0, 0.0);
  test::finish(s);
  advance(s.model, s.state, s.ws, 100);
  EXPECT_EQ(s.state.x[0], Vec3(0.01, 0.01, 0.01));
  EXPECT_EQ(s.state.v[0], Vec3::Zero());
  EXPECT_LT(s.state.x[1].z(), 0.01) << "the free element falls";
}

}  // namespace
}  // namespace qs::core
