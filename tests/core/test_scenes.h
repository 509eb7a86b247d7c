// Scenes shared by the core tests (Box2D habit: scenes are built by shared code, not by hand in
// each test). Header-only because tests/core/ compiles only *_test.cpp files into core_tests.
//
// Every builder returns a Model and a State ready to step: particles added, prepareState called,
// forces of the initial configuration evaluated (so the first half kick of velocity Verlet uses
// the right forces).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>

#include "core/contact_law.h"
#include "core/measure.h"
#include "core/model.h"
#include "core/particles.h"
#include "core/rng.h"
#include "core/state.h"
#include "core/step.h"
#include "core/workspace.h"

namespace qs::test {

inline constexpr double kQuartzDensity = 2650.0;  // grain density used throughout, kg/m^3

struct Scene {
  core::Model model;
  core::State state;
  core::Workspace ws;
};

inline double sphereMass(double r, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// A contact law with springs given directly (N/m) and no damping or friction unless set after.
inline core::ContactLaw directLaw(double kn, double kt) {
  core::ContactLaw law;
  law.stiffness = core::StiffnessRule::kDirect;
  law.kn = kn;
  law.kt = kt;
  law.damping = core::DampingRule::kCriticalFraction;
  law.damping_normal = 0.0;
  law.damping_tangential = 0.0;
  return law;
}

// A bounded box (centre, half width in m) with no walls and no gravity: an isolated system.
// Keep it tight: the neighbour cell grid spans the whole domain.
inline core::Model isolatedModel(const core::ContactLaw& law, double dt, const core::Vec3& centre,
                                 double half_width) {
  core::Model model;
  model.domain.lo = centre - core::Vec3::Constant(half_width);
  model.domain.hi = centre + core::Vec3::Constant(half_width);
  model.gravity = core::Vec3::Zero();
  model.contact = law;
  model.dt = dt;
  model.n_threads = 1;
  return model;
}

// Finishes a scene: sizes the per-wall arrays and evaluates the initial forces.
inline void finish(Scene& s) {
  core::prepareState(s.state, s.model.walls.size());
  core::evaluateForces(s.model, s.state, s.ws);
}

// Two spheres on the x axis, surfaces `gap` apart (m), approaching head on with relative speed
// `closing_speed` (m/s), the centre of mass at rest at the origin.
inline Scene headOnPair(const core::ContactLaw& law, double dt, double r_i, double r_j,
                        double closing_speed, double gap) {
  Scene s;
  s.model = isolatedModel(law, dt, core::Vec3::Zero(), 0.01);
  const double m_i = sphereMass(r_i, kQuartzDensity);
  const double m_j = sphereMass(r_j, kQuartzDensity);
  const double sep = r_i + r_j + gap;
  // Centre of mass at the origin and at rest.
  const double x_i = -sep * m_j / (m_i + m_j);
  core::addParticle(s.state, core::Vec3(x_i, 0.0, 0.0), r_i, kQuartzDensity);
  core::addParticle(s.state, core::Vec3(x_i + sep, 0.0, 0.0), r_j, kQuartzDensity);
  s.state.v[0] = core::Vec3(closing_speed * m_j / (m_i + m_j), 0.0, 0.0);
  s.state.v[1] = core::Vec3(-closing_speed * m_i / (m_i + m_j), 0.0, 0.0);
  finish(s);
  return s;
}

// One sphere of radius r resting on the plane z = 0 (inward normal +z) under gravity g tilted by
// theta about the y axis, so the slope runs down +x: gravity = g (sin theta, 0, -cos theta).
// The sphere starts at rest at the static overlap of its normal spring.
inline Scene sphereOnIncline(const core::ContactLaw& law, double dt, double r, double theta,
                             double g) {
  Scene s;
  // Small box: the neighbour cell grid spans the whole domain (cells of 2 r_max + skin).
  s.model.domain.lo = core::Vec3(-5.0 * r, -5.0 * r, -5.0 * r);
  s.model.domain.hi = core::Vec3(20.0 * r, 5.0 * r, 5.0 * r);
  s.model.gravity = g * core::Vec3(std::sin(theta), 0.0, -std::cos(theta));
  s.model.contact = law;
  s.model.dt = dt;
  s.model.n_threads = 1;
  core::Wall floor;
  floor.point = core::Vec3::Zero();
  floor.normal = core::Vec3::UnitZ();
  s.model.walls = {floor};
  const double m = sphereMass(r, kQuartzDensity);
  const double kn = core::normalStiffness(law, r, 0.0);
  const double delta = m * g * std::cos(theta) / kn;
  core::addParticle(s.state, core::Vec3(0.0, 0.0, r - delta), r, kQuartzDensity);
  finish(s);
  return s;
}

// The determinism pour: n_x * n_y * n_z spheres (log-normal radii, mean 0.9 mm) on a jittered
// grid, thrown at (0.8, 0, -1) m/s with random velocities and spins added, all drawn from an Rng
// seeded with `seed`, into a box periodic in x with walls at y = 0, y = L_y and a base at z = 0
// just under the lowest layer. The law is the wave rule with damping and friction, the step a
// quarter of the stable step.
// The pour's box: [0, hi], periodic in x, walls at y = 0, y = hi.y and a base at z = 0, the wave
// rule with damping and friction (the step is left to the scene).
inline core::Model pourBox(const core::Vec3& hi, int n_threads) {
  core::Model model;
  model.n_threads = n_threads;
  model.domain.lo = core::Vec3::Zero();
  model.domain.hi = hi;
  model.domain.periodic = {true, false, false};
  model.contact.stiffness = core::StiffnessRule::kWave;
  model.contact.damping = core::DampingRule::kCriticalFraction;
  model.contact.damping_normal = 0.2;
  model.contact.damping_tangential = 0.2;
  model.contact.friction = 0.5;
  model.contact.wall_friction = 0.4;
  core::Wall base;
  base.normal = core::Vec3::UnitZ();
  core::Wall left;
  left.normal = core::Vec3::UnitY();
  core::Wall right;
  right.point = core::Vec3(0.0, hi.y(), 0.0);
  right.normal = -core::Vec3::UnitY();
  model.walls = {base, left, right};
  return model;
}

inline Scene pour(int n_x, int n_y, int n_z, std::uint64_t seed, int n_threads) {
  constexpr double kSpacing = 2.2e-3;  // grid pitch, m (> 2 * r_max: no initial overlap)
  Scene s;
  s.model = pourBox(core::Vec3(n_x * kSpacing, n_y * kSpacing, (n_z + 4) * kSpacing), n_threads);
  core::Model& model = s.model;

  core::Rng rng(seed);
  core::RadiusDistribution dist;
  dist.mean = 0.9e-3;
  dist.sd = 0.08e-3;
  dist.r_min = 0.7e-3;
  dist.r_max = 1.05e-3;
  const std::size_t n = static_cast<std::size_t>(n_x) * n_y * n_z;
  const std::vector<double> radius = core::logNormalRadii(dist, n, rng);
  std::size_t k = 0;
  for (int iz = 0; iz < n_z; ++iz) {
    for (int iy = 0; iy < n_y; ++iy) {
      for (int ix = 0; ix < n_x; ++ix, ++k) {
        const double jitter = 0.04e-3;
        const core::Vec3 x((ix + 0.5) * kSpacing + core::uniform(rng, -jitter, jitter),
                           (iy + 0.5) * kSpacing + core::uniform(rng, -jitter, jitter),
                           1.1e-3 + iz * kSpacing + core::uniform(rng, -jitter, jitter));
        core::addParticle(s.state, x, radius[k], kQuartzDensity);
        for (int a = 0; a < 3; ++a) {
          s.state.v[k][a] = core::uniform(rng, -0.5, 0.5);
          s.state.w[k][a] = core::uniform(rng, -200.0, 200.0);
        }
        s.state.v[k] += core::Vec3(0.8, 0.0, -1.0);  // thrown down and across the x seam
      }
    }
  }
  s.state.rng = rng;
  model.dt = 0.25 * core::stableTimeStep(model.contact, s.state.radius, s.state.mass);
  finish(s);
  return s;
}

}  // namespace qs::test
