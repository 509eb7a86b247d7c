// Conservation of linear and angular momentum in an isolated, gravity-free cluster of spheres
// colliding with friction and damping (measure.h: linearMomentum, angularMomentum incl. spins).
#include "core/measure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <utility>

#include "core/contact_law.h"
#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

// Pair forces are equal and opposite bit for bit (one value, added to one particle and
// subtracted from the other), and the pair torques a_i n x f and a_j n x f with a_i + a_j = |d|
// balance the orbital moment d x f up to the rounding of d = |d| n. Velocity Verlet then
// conserves both momenta exactly in exact arithmetic, so only rounding remains: ~1e-16 per
// operation, growing like sqrt(steps) ~ 1e2 here. The 1e-10 asked for leaves four decades.
constexpr double kMomentumRelTol = 1.0e-10;

constexpr int kSpheres = 50;
constexpr std::int64_t kSteps = 6000;

struct ClusterRun {
  Vec3 p0, l0, p1, l1;
  double p_scale, l_scale;  // sums of the magnitudes of the particles' momenta at the start
  std::size_t contact_onsets;
  double ke0, ke1;
};

// Fifty spheres (radii 0.8-1.2 mm) placed without overlap in a ball of 6 mm around a centre
// off the origin, converging on it at up to 1 m/s, plus a drift, a rigid rotation, and random
// velocities and spins: an implosion with many frictional, damped collisions.
ClusterRun runCluster() {
  ContactLaw law;  // wave stiffness, zeta = 0.2
  law.friction = 0.5;
  test::Scene s;
  Rng rng(20261214);
  const Vec3 centre(0.03, -0.02, 0.01);
  const double ball = 6.0e-3;
  while (static_cast<int>(s.state.size()) < kSpheres) {
    const double r = uniform(rng, 0.8e-3, 1.2e-3);
    const Vec3 x = centre + Vec3(uniform(rng, -ball, ball), uniform(rng, -ball, ball),
                                 uniform(rng, -ball, ball));
    if ((x - centre).norm() > ball) continue;
    bool free = true;
    for (std::size_t j = 0; j < s.state.size(); ++j) {
      free = free && (s.state.x[j] - x).norm() > r + s.state.radius[j] + 1.0e-5;
    }
    if (free) addParticle(s.state, x, r, test::kQuartzDensity);
  }
  const Vec3 drift(0.1, 0.3, -0.2);  // not parallel to the centre: a large orbital L
  const Vec3 omega(20.0, -40.0, 60.0);  // rigid rotation of the cluster, rad/s
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    const Vec3 rel = s.state.x[i] - centre;
    Vec3 noise(uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2));
    s.state.v[i] = drift - (1.0 / ball) * rel + omega.cross(rel) + noise;
    for (int a = 0; a < 3; ++a) s.state.w[i][a] = uniform(rng, -300.0, 300.0);
  }
  const double dt = 0.2 * stableTimeStep(law, s.state.radius, s.state.mass);
  s.model = test::isolatedModel(law, dt, centre, 0.03);
  test::finish(s);

  ClusterRun out;
  out.p0 = linearMomentum(s.state);
  out.l0 = angularMomentum(s.state);
  out.ke0 = kineticEnergy(s.state);
  out.p_scale = 0.0;
  out.l_scale = 0.0;
  for (std::size_t i = 0; i < s.state.size(); ++i) {
    out.p_scale += s.state.mass[i] * s.state.v[i].norm();
    out.l_scale += (s.state.mass[i] * s.state.x[i].cross(s.state.v[i])).norm() +
                   s.state.inertia[i] * s.state.w[i].norm();
  }
  // Count contact onsets: pairs touching now that were not touching at the previous step.
  std::set<std::pair<std::uint32_t, std::uint32_t>> before, now;
  out.contact_onsets = 0;
  for (std::int64_t k = 0; k < kSteps; ++k) {
    step(s.model, s.state, s.ws);
    now.clear();
    const ContactList& cl = s.state.contacts;
    for (std::size_t i = 0; i < s.state.size(); ++i) {
      for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
        if (s.ws.pair_touching[p]) now.emplace(static_cast<std::uint32_t>(i), cl.partner[p]);
      }
    }
    for (const auto& pr : now) out.contact_onsets += before.count(pr) == 0;
    std::swap(before, now);
  }
  out.p1 = linearMomentum(s.state);
  out.l1 = angularMomentum(s.state);
  out.ke1 = kineticEnergy(s.state);
  return out;
}

TEST(Momentum, ConservedInIsolatedFrictionalCluster) {
  const ClusterRun run = runCluster();
  // The totals are of the order of the sums of magnitudes, so "relative to the total" and
  // "relative to the parts" differ by less than a decade.
  ASSERT_GT(run.p0.norm(), 0.1 * run.p_scale);
  ASSERT_GT(run.l0.norm(), 0.1 * run.l_scale);
  EXPECT_GT(run.contact_onsets, 100u) << "the cluster should collide many times";
  EXPECT_LT(run.ke1, 0.9 * run.ke0) << "damping and friction should have dissipated energy";
  EXPECT_LT((run.p1 - run.p0).norm(), kMomentumRelTol * run.p0.norm())
      << "p0 = " << run.p0.transpose() << ", p1 = " << run.p1.transpose();
  EXPECT_LT((run.l1 - run.l0).norm(), kMomentumRelTol * run.l0.norm())
      << "L0 = " << run.l0.transpose() << ", L1 = " << run.l1.transpose();
  std::printf("cluster: %zu contact onsets, kinetic energy %.3g -> %.3g J, |dp|/|p| = %.2g, "
              "|dL|/|L| = %.2g\n",
              run.contact_onsets, run.ke0, run.ke1, (run.p1 - run.p0).norm() / run.p0.norm(),
              (run.l1 - run.l0).norm() / run.l0.norm());
}

}  // namespace
}  // namespace qs::core
