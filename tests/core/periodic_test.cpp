// Periodic boundaries: a sphere crossing the seam keeps its velocity, and a contact across the
// seam gives the same forces, torques and spring history as the same pair in the interior.
#include "core/domain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "core/contact_law.h"
#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

constexpr double kL = 0.02;   // box edge, m
constexpr double kR = 1.0e-3;  // sphere radius, m

// The seam pair and the interior pair differ only in the rounding of x_j - x_i: ulp(kL) ~ 3e-18 m
// against an overlap of ~1e-5 m, ~1e-12 relative per step, accumulated over a few hundred steps.
// 1e-9 of the force scale leaves three decades of margin.
constexpr double kSeamRelTol = 1.0e-9;

Model periodicModel(int axes) {
  Model model;
  model.domain.lo = Vec3::Zero();
  model.domain.hi = Vec3::Constant(kL);
  model.domain.periodic = {(axes & 1) != 0, (axes & 2) != 0, false};
  model.gravity = Vec3::Zero();
  model.contact.friction = 0.3;
  model.n_threads = 1;
  const double m = test::sphereMass(kR, test::kQuartzDensity);
  model.dt = 0.005 * stableTimeStep(model.contact, {kR}, {m});
  return model;
}

TEST(Periodic, CrossingTheSeamKeepsVelocity) {
  for (int axes : {1, 3}) {
    test::Scene s;
    s.model = periodicModel(axes);
    s.model.dt = 1.0e-4;
    addParticle(s.state, Vec3(kL - 0.2e-3, kL - 0.3e-3, 0.01), kR, test::kQuartzDensity);
    const Vec3 v(1.0, axes == 3 ? 0.7 : 0.0, -0.3);
    s.state.v[0] = v;
    test::finish(s);
    bool crossed = false;
    for (int k = 0; k < 40; ++k) {
      const double x_before = s.state.x[0].x();
      step(s.model, s.state, s.ws);
      crossed = crossed || s.state.x[0].x() < x_before;
      EXPECT_EQ(s.state.v[0], v) << "step " << k;
      for (int a = 0; a < 2; ++a) {
        if (!s.model.domain.periodic[a]) continue;
        EXPECT_GE(s.state.x[0][a], 0.0);
        EXPECT_LT(s.state.x[0][a], kL);
      }
    }
    EXPECT_TRUE(crossed) << "the sphere should have wrapped in x";
    // Unwrapped travel is the straight line.
    EXPECT_NEAR((s.state.travel[0] - v * s.state.time).norm(), 0.0, 1e-12);
  }
}

// Two touching spheres straddling the seam(s), sliding against each other and spinning, and
// the same pair shifted by half a box into the interior. Both are stepped until they separate;
// at every step forces, torques and velocities must agree.
void compareSeamWithInterior(int axes, const Vec3& offset_from_corner) {
  test::Scene seam, inner;
  seam.model = periodicModel(axes);
  inner.model = seam.model;
  // Pair direction mostly along x (and y), overlap 1 % of r.
  Vec3 dir(1.0, axes == 3 ? 0.6 : 0.1, 0.2);
  dir.normalize();
  const double sep = 2.0 * kR * 0.99;
  const Vec3 xi = Vec3(kL, kL, 0.5 * kL) - offset_from_corner;  // just inside the upper seam(s)
  Vec3 xj = xi + sep * dir;
  const Vec3 shift(0.5 * kL, axes == 3 ? 0.5 * kL : 0.0, 0.0);
  for (test::Scene* s : {&seam, &inner}) {
    const Vec3 d = s == &inner ? Vec3(-shift) : Vec3::Zero();
    Vec3 a = xi + d;
    Vec3 b = xj + d;
    wrapPosition(s->model.domain, a);
    wrapPosition(s->model.domain, b);
    addParticle(s->state, a, kR, test::kQuartzDensity);
    addParticle(s->state, b, 1.2 * kR, test::kQuartzDensity);
    s->state.v[0] = Vec3(0.02, -0.05, 0.03);
    s->state.v[1] = Vec3(-0.03, 0.04, -0.02);
    s->state.w[0] = Vec3(30.0, -10.0, 20.0);
    s->state.w[1] = Vec3(-5.0, 25.0, 10.0);
    test::finish(*s);
  }
  // The seam pair is really split: its centres are more than half a box apart in storage.
  ASSERT_GT(std::abs(seam.state.x[1].x() - seam.state.x[0].x()), 0.5 * kL);
  ASSERT_LT(std::abs(inner.state.x[1].x() - inner.state.x[0].x()), 0.5 * kL);
  const double f_scale = seam.state.force[0].norm();
  ASSERT_GT(f_scale, 0.0) << "the seam pair should touch";
  const double t_scale = kR * f_scale;
  int touching_steps = 0;
  for (int k = 0; k < 20000 && seam.state.force[0].norm() > 0.0; ++k) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_LT((seam.state.force[i] - inner.state.force[i]).norm(), kSeamRelTol * f_scale)
          << "step " << k << " particle " << i;
      EXPECT_LT((seam.state.torque[i] - inner.state.torque[i]).norm(), kSeamRelTol * t_scale)
          << "step " << k << " particle " << i;
    }
    ASSERT_EQ(seam.state.contacts.size(), inner.state.contacts.size());
    for (std::size_t p = 0; p < seam.state.contacts.size(); ++p) {
      EXPECT_LT((seam.state.contacts.spring[p] - inner.state.contacts.spring[p]).norm(),
                kSeamRelTol * kR);
    }
    step(seam.model, seam.state, seam.ws);
    step(inner.model, inner.state, inner.ws);
    ++touching_steps;
  }
  EXPECT_GT(touching_steps, 50) << "the contact should last long enough to build a spring";
  EXPECT_EQ(inner.state.force[0].norm(), 0.0) << "both copies separate at the same step";
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT((seam.state.v[i] - inner.state.v[i]).norm(), 1e-9);
    EXPECT_LT((seam.state.w[i] - inner.state.w[i]).norm(), 1e-9 / kR);
  }
}

TEST(Periodic, ContactAcrossXSeamEqualsInteriorCopy) {
  compareSeamWithInterior(1, Vec3(0.6 * kR, 0.0, 0.0) + Vec3(0.0, 0.4 * kL, 0.0));
}

TEST(Periodic, ContactAcrossXAndYSeamsEqualsInteriorCopy) {
  compareSeamWithInterior(3, Vec3(0.6 * kR, 0.5 * kR, 0.0));
}

TEST(Periodic, MinimumImageTakesTheShortSide) {
  Domain d;
  d.hi = Vec3(1.0, 2.0, 3.0);
  d.periodic = {true, true, false};
  const Vec3 m = minimumImage(d, Vec3(0.9, -1.5, 2.9));
  EXPECT_DOUBLE_EQ(m.x(), 0.9 - 1.0);
  EXPECT_DOUBLE_EQ(m.y(), -1.5 + 2.0);
  EXPECT_DOUBLE_EQ(m.z(), 2.9);  // not periodic: unchanged
  Vec3 x(1.0, -0.5, 5.0);
  wrapPosition(d, x);
  EXPECT_DOUBLE_EQ(x.x(), 0.0);
  EXPECT_DOUBLE_EQ(x.y(), 1.5);
  EXPECT_DOUBLE_EQ(x.z(), 5.0);
}

}  // namespace
}  // namespace qs::core
