// Contact forces against theory: the restitution of a head-on collision for both damping rules,
// energy conservation of an undamped collision, and a sphere on an incline that rolls or slides
// (normal spring, tangential spring, Coulomb slider and the moments checked together).
#include "core/contact_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/contact_law.h"
#include "core/measure.h"
#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

using test::Scene;

// The acceptance band for the restitution of a collision: 1 % of the target.
constexpr double kRestitutionTol = 0.01;
// Against the exact no-tension restitution (below) the only error left is the time
// discretisation: with omega*dt = 1e-3 the contact starts and ends within one step, an
// O(omega*dt) = 1e-3 error in the contact duration; 2e-3 allows a factor two on that.
constexpr double kNoTensionTol = 2.0e-3;
// omega*dt for the restitution runs (~3,000 steps per contact).
constexpr double kOmegaDtRestitution = 1.0e-3;
// Velocity Verlet keeps a shadow energy; the energy itself errs by O((omega*dt)^2) within the
// contact and by O((omega*dt)^2) at the step in which the contact switches on mid-step. With
// omega*dt = 2e-4 both are ~4e-8, well under the 1e-6 asked for.
constexpr double kOmegaDtEnergy = 2.0e-4;
constexpr double kEnergyTol = 1.0e-6;
// The acceptance band for the incline accelerations, 2 %. The model's own deviation is the
// lever arm r - delta instead of r, delta/r ~ 1e-6 here.
constexpr double kInclineTol = 0.02;

constexpr double kRadiusI = 1.0e-3;   // m
constexpr double kRadiusJ = 1.5e-3;   // m: unequal, so the reduced mass matters
constexpr double kClosing = 0.1;      // closing speed, m/s
constexpr double kG = 9.81;           // m/s^2

double reducedMass(double r_i, double r_j) {
  const double m_i = test::sphereMass(r_i, test::kQuartzDensity);
  const double m_j = test::sphereMass(r_j, test::kQuartzDensity);
  return m_i * m_j / (m_i + m_j);
}

// Restitution of a linear spring-dashpot that cannot pull (Schwager & Poeschel 2007): the
// particles separate when the force k*delta + c*d(delta)/dt reaches zero, slightly before
// delta = 0. With delta = (v0/wd) exp(-z*w*t) sin(wd*t), wd = w*sqrt(1-z^2), the force vanishes
// at tan(wd*t) = -2*z*sqrt(1-z^2)/(1-2z^2), and e = -d(delta)/dt / v0 there. For z -> 0 it
// tends to restitutionFromDamping(z); the two differ by ~2z^2.
double noTensionRestitution(double zeta) {
  const double s = std::sqrt(1.0 - zeta * zeta);
  const double phase = std::numbers::pi - std::atan2(2.0 * zeta * s, 1.0 - 2.0 * zeta * zeta);
  const double t = phase / s;  // in units of 1/omega
  return -std::exp(-zeta * t) * (std::cos(phase) - zeta / s * std::sin(phase));
}

// Steps a head-on pair until it has touched and separated; returns the restitution
// e = (relative speed after) / (relative speed before). Records the largest relative deviation
// of kinetic + normal spring energy from its initial value when `energy_dev` is given.
double collide(Scene& s, double closing_speed, double kn, double* energy_dev = nullptr) {
  const double e0 = kineticEnergy(s.state);
  bool touched = false;
  for (std::int64_t k = 0; k < 10'000'000; ++k) {
    step(s.model, s.state, s.ws);
    const double dist = (s.state.x[1] - s.state.x[0]).norm();
    const double overlap = s.state.radius[0] + s.state.radius[1] - dist;
    if (energy_dev != nullptr) {
      const double spring = overlap > 0.0 ? 0.5 * kn * overlap * overlap : 0.0;
      const double dev = std::abs(kineticEnergy(s.state) + spring - e0) / e0;
      if (dev > *energy_dev) *energy_dev = dev;
    }
    if (overlap > 0.0) touched = true;
    const double v_rel = s.state.v[1].x() - s.state.v[0].x();
    if (touched && overlap < 0.0 && v_rel > 0.0) return v_rel / closing_speed;
  }
  ADD_FAILURE() << "the pair never separated";
  return 0.0;
}

Scene pairFor(const ContactLaw& law, double omega_dt) {
  const double omega = std::sqrt(law.kn / reducedMass(kRadiusI, kRadiusJ));
  const double dt = omega_dt / omega;
  return test::headOnPair(law, dt, kRadiusI, kRadiusJ, kClosing, 5.0 * kClosing * dt);
}

TEST(Collision, CriticalFractionGivesItsRestitution) {
  // zeta for e = 0.9: small enough that the no-tension shift 2 zeta^2 = 0.2 % stays inside
  // the 1 % band around the textbook exp(-pi zeta / sqrt(1 - zeta^2)).
  const double zeta = dampingFromRestitution(0.9);
  ContactLaw law = test::directLaw(1.0e4, 2.0 / 7.0 * 1.0e4);
  law.damping_normal = zeta;
  law.damping_tangential = zeta;
  Scene s = pairFor(law, kOmegaDtRestitution);
  const double e = collide(s, kClosing, law.kn);
  EXPECT_NEAR(e / restitutionFromDamping(zeta), 1.0, kRestitutionTol) << "e = " << e;
  EXPECT_NEAR(e / noTensionRestitution(zeta), 1.0, kNoTensionTol) << "e = " << e;
}

TEST(Collision, StrongCriticalFractionMatchesNoTensionRestitution) {
  // The peers' e = 0.5 (zeta = 0.215): the no-tension clamp moves e well beyond 1 %
  // of the textbook value, and the exact no-tension restitution still holds.
  const double zeta = dampingFromRestitution(0.5);
  ContactLaw law = test::directLaw(1.0e4, 2.0 / 7.0 * 1.0e4);
  law.damping_normal = zeta;
  Scene s = pairFor(law, kOmegaDtRestitution);
  const double e = collide(s, kClosing, law.kn);
  EXPECT_NEAR(e / noTensionRestitution(zeta), 1.0, kNoTensionTol) << "e = " << e;
  EXPECT_GT(e, restitutionFromDamping(zeta)) << "a contact that never pulls loses less";
}

TEST(Collision, PerMassGammaGivesItsRestitution) {
  // LAMMPS-style c = gamma * m_eff: the damping ratio is gamma / (2 omega), omega^2 = kn/m_eff.
  ContactLaw law = test::directLaw(1.0e4, 2.0 / 7.0 * 1.0e4);
  law.damping = DampingRule::kPerMass;
  const double omega = std::sqrt(law.kn / reducedMass(kRadiusI, kRadiusJ));
  const double zeta = dampingFromRestitution(0.9);
  law.damping_normal = 2.0 * zeta * omega;  // gamma_n, 1/s
  law.damping_tangential = 0.5 * law.damping_normal;
  Scene s = pairFor(law, kOmegaDtRestitution);
  const double e = collide(s, kClosing, law.kn);
  EXPECT_NEAR(e / restitutionFromDamping(law.damping_normal / (2.0 * omega)), 1.0,
              kRestitutionTol)
      << "e = " << e;
  EXPECT_NEAR(e / noTensionRestitution(zeta), 1.0, kNoTensionTol) << "e = " << e;
}

TEST(Collision, PeersGammaMatchesNoTensionRestitution) {
  // The benchmark's kn = 634 N/m, gamma_n = 4605 1/s, for this pair's reduced mass.
  ContactLaw law = test::directLaw(634.0, 2.0 / 7.0 * 634.0);
  law.damping = DampingRule::kPerMass;
  law.damping_normal = 4605.0;
  law.damping_tangential = 0.5 * 4605.0;
  const double omega = std::sqrt(law.kn / reducedMass(kRadiusI, kRadiusJ));
  const double zeta = law.damping_normal / (2.0 * omega);
  ASSERT_LT(zeta, 1.0 / std::sqrt(2.0)) << "the no-tension formula needs zeta < 1/sqrt(2)";
  Scene s = pairFor(law, kOmegaDtRestitution);
  const double e = collide(s, kClosing, law.kn);
  EXPECT_NEAR(e / noTensionRestitution(zeta), 1.0, kNoTensionTol) << "e = " << e;
}

TEST(Collision, UndampedConservesKineticPlusSpringEnergy) {
  ContactLaw law = test::directLaw(1.0e4, 2.0 / 7.0 * 1.0e4);
  Scene s = pairFor(law, kOmegaDtEnergy);
  double dev = 0.0;
  const double e = collide(s, kClosing, law.kn, &dev);
  EXPECT_LT(dev, kEnergyTol);
  EXPECT_NEAR(e, 1.0, kEnergyTol);
}

TEST(Collision, WaveStiffnessCollisionIsElasticWithoutDamping) {
  // The wave rule's pair spring, same check at the same omega*dt.
  ContactLaw law;
  law.damping_normal = 0.0;
  law.damping_tangential = 0.0;
  const double kn = normalStiffness(law, kRadiusI, kRadiusJ);
  const double dt = kOmegaDtEnergy / std::sqrt(kn / reducedMass(kRadiusI, kRadiusJ));
  Scene s = test::headOnPair(law, dt, kRadiusI, kRadiusJ, kClosing, 5.0 * kClosing * dt);
  double dev = 0.0;
  collide(s, kClosing, kn, &dev);
  EXPECT_LT(dev, kEnergyTol);
}

// --- A sphere on an incline -------------------------------------------------------------------

struct InclineMotion {
  double accel;  // d(v_x)/dt down the slope, m/s^2
  double spin;   // d(w_y)/dt, rad/s^2
  double slip_begin, slip_end;  // contact-point slip speed v_x - s*w_y at the window ends, m/s
  double v_end;                 // v_x at the end of the window, m/s
};

// Lets the sphere settle onto the wall (the tangential spring's transient dies out in ~1e-4 s
// at zeta = 0.2), then measures over the window [2 ms, 10 ms].
InclineMotion rollDown(double theta, double mu) {
  constexpr double kR = 1.0e-3;
  constexpr double kWindowBegin = 2.0e-3;  // s
  constexpr double kWindowEnd = 10.0e-3;   // s
  ContactLaw law;  // wave stiffness of the default grain, zeta = 0.2
  law.wall_friction = mu;
  const double m = test::sphereMass(kR, test::kQuartzDensity);
  const double dt = 0.1 * stableTimeStep(law, {kR}, {m});
  Scene s = test::sphereOnIncline(law, dt, kR, theta, kG);
  const auto slip = [&] { return s.state.v[0].x() - s.state.x[0].z() * s.state.w[0].y(); };
  advance(s.model, s.state, s.ws, static_cast<std::int64_t>(kWindowBegin / dt));
  const double t0 = s.state.time;
  const double v0 = s.state.v[0].x();
  const double w0 = s.state.w[0].y();
  InclineMotion out;
  out.slip_begin = slip();
  advance(s.model, s.state, s.ws, static_cast<std::int64_t>((kWindowEnd - kWindowBegin) / dt));
  const double span = s.state.time - t0;
  out.accel = (s.state.v[0].x() - v0) / span;
  out.spin = (s.state.w[0].y() - w0) / span;
  out.slip_end = slip();
  out.v_end = s.state.v[0].x();
  EXPECT_NEAR(s.state.v[0].z(), 0.0, 1e-6) << "the sphere should stay on the wall";
  return out;
}

TEST(Incline, RollsWithoutSlippingBelowTheFrictionLimit) {
  constexpr double kMu = 0.2;
  for (double theta_deg : {10.0, 30.0}) {
    const double theta = theta_deg * std::numbers::pi / 180.0;
    ASSERT_LE(std::tan(theta), 3.5 * kMu);
    const InclineMotion m = rollDown(theta, kMu);
    const double a = 5.0 / 7.0 * kG * std::sin(theta);
    EXPECT_NEAR(m.accel / a, 1.0, kInclineTol) << "theta " << theta_deg << " deg";
    // Rolling: the spin follows the velocity, a = r * dw/dt.
    EXPECT_NEAR(m.spin * 1.0e-3 / a, 1.0, kInclineTol) << "theta " << theta_deg << " deg";
    // The contact point does not slip (a small fraction of the speed it has reached).
    EXPECT_LT(std::abs(m.slip_end), 1e-3 * m.v_end) << "theta " << theta_deg << " deg";
  }
}

TEST(Incline, SlidesAndSpinsUpBeyondTheFrictionLimit) {
  constexpr double kMu = 0.2;
  constexpr double kR = 1.0e-3;
  for (double theta_deg : {40.0, 60.0}) {
    const double theta = theta_deg * std::numbers::pi / 180.0;
    ASSERT_GT(std::tan(theta), 3.5 * kMu);
    const InclineMotion m = rollDown(theta, kMu);
    const double a = kG * (std::sin(theta) - kMu * std::cos(theta));
    const double alpha = 5.0 * kMu * kG * std::cos(theta) / (2.0 * kR);
    EXPECT_NEAR(m.accel / a, 1.0, kInclineTol) << "theta " << theta_deg << " deg";
    EXPECT_NEAR(m.spin / alpha, 1.0, kInclineTol) << "theta " << theta_deg << " deg";
    // Sliding: the slip grows at a - r*alpha.
    EXPECT_GT(m.slip_end, m.slip_begin) << "theta " << theta_deg << " deg";
  }
}

TEST(WallContact, NeverPulls) {
  // A sphere leaving a wall fast with heavy normal damping: the dashpot would pull it back;
  // the force must stay compressive (>= 0 along the wall normal) at every step.
  ContactLaw law;
  law.damping_normal = 0.9;
  const double r = 1.0e-3;
  const double m = test::sphereMass(r, test::kQuartzDensity);
  const double dt = 0.05 * stableTimeStep(law, {r}, {m});
  Scene s = test::sphereOnIncline(law, dt, r, 0.0, 0.0);
  s.state.x[0].z() = r - 1.0e-6;
  s.state.v[0] = Vec3(0.0, 0.0, 1.0);
  evaluateForces(s.model, s.state, s.ws);
  for (int k = 0; k < 200; ++k) {
    EXPECT_GE(s.state.force[0].z(), 0.0) << "step " << k;
    step(s.model, s.state, s.ws);
  }
  EXPECT_GT(s.state.x[0].z(), r) << "the sphere should have left the wall";
}

}  // namespace
}  // namespace qs::core
