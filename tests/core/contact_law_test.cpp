// The contact law's constants against their formulas: wave-theory stiffness, restitution <->
// damping, and the stable time step.
#include "core/contact_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

// Closed-form quantities computed two ways: a few roundings apart.
constexpr double kFormulaRelTol = 1.0e-12;

constexpr double kPi = std::numbers::pi;

// The grain: E = 7e7 Pa, nu = 0.25, rho = 2650 kg/m^3 unless a test says otherwise.
ContactLaw grain(double nu = 0.25) {
  ContactLaw law;
  law.youngs_modulus = 7.0e7;
  law.poisson_ratio = nu;
  law.grain_density = 2650.0;
  return law;
}

TEST(WaveStiffness, EqualSpheresCarryThePWave) {
  for (double nu : {0.0, 0.25, 0.3, 0.45}) {
    const ContactLaw law = grain(nu);
    const double rho = law.grain_density;
    const double e = law.youngs_modulus;
    const double vp2 = e * (1.0 - nu) / (rho * (1.0 + nu) * (1.0 - 2.0 * nu));
    const double vs2 = e / (2.0 * rho * (1.0 + nu));
    EXPECT_NEAR(pWaveSpeed(law) / std::sqrt(vp2), 1.0, kFormulaRelTol);
    EXPECT_NEAR(sWaveSpeed(law) / std::sqrt(vs2), 1.0, kFormulaRelTol);
    for (double r : {0.1e-3, 1.0e-3, 5.0e-3}) {
      const double kn = normalStiffness(law, r, r);
      const double kt = tangentialStiffness(law, r, r);
      EXPECT_NEAR(kn / (kPi / 3.0 * rho * vp2 * r), 1.0, kFormulaRelTol) << "nu " << nu;
      EXPECT_NEAR(kt / kn, (1.0 - 2.0 * nu) / (2.0 * (1.0 - nu)), kFormulaRelTol) << "nu " << nu;
      // A chain of spheres (mass m, spacing 2r, spring kn) carries long waves at
      // 2r * sqrt(kn/m): that is the P-wave speed by construction.
      const double m = test::sphereMass(r, rho);
      EXPECT_NEAR(2.0 * r * std::sqrt(kn / m) / pWaveSpeed(law), 1.0, kFormulaRelTol);
      EXPECT_NEAR(2.0 * r * std::sqrt(kt / m) / sWaveSpeed(law), 1.0, kFormulaRelTol);
    }
  }
}

TEST(WaveStiffness, UnequalSpheresAndWallsUseTheSeriesRadius) {
  const ContactLaw law = grain();
  const double k_per_r = normalStiffnessPerRadius(law);
  // Two half-springs 2*k_per_r*r_i and 2*k_per_r*r_j in series.
  const double r_i = 1.0e-3, r_j = 3.0e-3;
  const double series = 1.0 / (1.0 / (2.0 * k_per_r * r_i) + 1.0 / (2.0 * k_per_r * r_j));
  EXPECT_NEAR(normalStiffness(law, r_i, r_j) / series, 1.0, kFormulaRelTol);
  EXPECT_NEAR(normalStiffness(law, r_j, r_i) / series, 1.0, kFormulaRelTol);
  // A rigid wall is a half-spring of the sphere alone.
  EXPECT_NEAR(normalStiffness(law, r_i, 0.0) / (2.0 * k_per_r * r_i), 1.0, kFormulaRelTol);
}

TEST(WaveStiffness, DirectRuleIgnoresRadii) {
  ContactLaw law = test::directLaw(634.0, 181.0);
  EXPECT_EQ(normalStiffness(law, 1.0e-3, 2.0e-3), 634.0);
  EXPECT_EQ(tangentialStiffness(law, 1.0e-3, 0.0), 181.0);
}

// Bonus: a chain of equal spheres, pre-compressed between two walls and set ringing in its
// lowest axial mode, rings at the frequency lattice theory gives for its springs; for a long
// chain that is the P wave crossing the chain, which ties the simulated chain (not only the
// formula) to the material's wave speed.
//
// Chain: N masses m, N-1 inner springs kn, two end springs k_w = 2 kn (a sphere on a wall has
// rbar = 2r: the wall acts as a mirror sphere). u_i = sin(q (i + 1/2)) with q = pi/N is then an
// exact eigenvector: the end equation m w^2 u_0 = kn (3 u_0 - u_1) reduces to the interior one,
// m w^2 = 2 kn (1 - cos q), because sin(3q/2) = sin(q/2) (1 + 2 cos q). Hence
// omega = 2 sqrt(kn/m) sin(q/2).
TEST(WaveStiffness, ChainOfSpheresRingsAtItsLatticeFrequency) {
  constexpr int kN = 40;
  constexpr double kR = 1.0e-3;
  // Mode frequency from zero crossings over 3 periods at 600 steps per period: Verlet's own
  // frequency error is (omega dt)^2/24 ~ 5e-6 and linear interpolation of the crossings errs by
  // O((omega dt)^2) ~ 1e-4 of a step; 1e-4 relative is safe.
  constexpr double kModeRelTol = 1.0e-4;
  ContactLaw law = grain();
  law.damping_normal = 0.0;
  law.damping_tangential = 0.0;
  const double m = test::sphereMass(kR, law.grain_density);
  const double kn = normalStiffness(law, kR, kR);
  const double kw = normalStiffness(law, kR, 0.0);
  ASSERT_NEAR(kw / kn, 2.0, kFormulaRelTol);
  const double omega = 2.0 * std::sqrt(kn / m) * std::sin(kPi / (2.0 * kN));

  test::Scene s;
  s.model.gravity = Vec3::Zero();
  s.model.contact = law;
  s.model.n_threads = 1;
  const double pre = 1.0e-6;  // static overlap of every contact, m (keeps every spring loaded)
  // Equal forces everywhere: inner overlaps pre, end overlaps kn*pre/kw = pre/2.
  const double end = kn * pre / kw;
  const double length = 2.0 * (kR - end) + (kN - 1) * (2.0 * kR - pre);
  s.model.domain.lo = Vec3(-0.01, -0.01, -0.01);
  s.model.domain.hi = Vec3(length + 0.01, 0.01, 0.01);
  Wall left, right;
  left.normal = Vec3::UnitX();
  right.point = Vec3(length, 0.0, 0.0);
  right.normal = -Vec3::UnitX();
  s.model.walls = {left, right};
  for (int i = 0; i < kN; ++i) {
    addParticle(s.state, Vec3(kR - end + i * (2.0 * kR - pre), 0.0, 0.0), kR, law.grain_density);
  }
  // Start in the lowest mode: its shape as velocity, displacement amplitude 0.1 * pre so every
  // contact stays compressed (linear).
  const double v_amp = 0.1 * pre * omega;
  for (int i = 0; i < kN; ++i) {
    s.state.v[i].x() = v_amp * std::sin(kPi * (i + 0.5) / kN);
  }
  s.model.dt = 2.0 * kPi / omega / 600.0;
  test::finish(s);
  // The centre-of-mass velocity oscillates as cos(omega t): zero crossings every half period.
  const auto vcm = [&] {
    double sum = 0.0;
    for (int i = 0; i < kN; ++i) sum += s.state.v[i].x();
    return sum / kN;
  };
  std::vector<double> crossings;
  double prev = vcm();
  for (int k = 0; k < 600 * 4 && crossings.size() < 7; ++k) {
    step(s.model, s.state, s.ws);
    const double now = vcm();
    if ((prev > 0.0) != (now > 0.0)) {
      const double frac = prev / (prev - now);
      crossings.push_back(s.state.time - s.model.dt * (1.0 - frac));
    }
    prev = now;
  }
  ASSERT_GE(crossings.size(), 7u);
  const double period = (crossings[6] - crossings[0]) / 3.0;
  EXPECT_NEAR(2.0 * kPi / period / omega, 1.0, kModeRelTol);
  // The P wave across the chain: omega -> pi V_p / (2 r N) as N grows; for N = 40 the lattice
  // factor sin(x)/x at x = pi/80 is 1 - 2.6e-4.
  constexpr double kLongWaveTol = 5.0e-4;
  const double period_omega = 2.0 * kPi / period;
  EXPECT_NEAR(period_omega / (kPi * pWaveSpeed(law) / (kN * 2.0 * kR)), 1.0, kLongWaveTol);
}

TEST(Restitution, DampingRoundTrip) {
  for (double e : {0.1, 0.5, 0.9, 0.99}) {
    EXPECT_NEAR(restitutionFromDamping(dampingFromRestitution(e)), e, kFormulaRelTol);
  }
  EXPECT_EQ(restitutionFromDamping(0.0), 1.0);
  EXPECT_EQ(restitutionFromDamping(1.0), 0.0);
  // The textbook value for the peers' e = 0.5.
  EXPECT_NEAR(dampingFromRestitution(0.5), -std::log(0.5) / std::sqrt(kPi * kPi + std::log(0.5) *
                                                                                      std::log(0.5)),
              kFormulaRelTol);
}

// dt = 2 (sqrt(1 + zeta^2) - zeta) / omega, omega^2 = max(kn, 3.5 kt) / m_eff.
double expectedStableStep(double kn, double kt, double m_eff, double zeta) {
  const double omega = std::sqrt(std::max(kn, 3.5 * kt) / m_eff);
  return 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega;
}

TEST(StableTimeStep, MatchesTheFormulaForAKnownPair) {
  const double r = 1.0e-3;
  const double m = test::sphereMass(r, 2650.0);
  const double m_eff = 0.5 * m;  // two equal spheres
  {
    // Wave rule: kt/kn = 1/3 at nu = 0.25, so 3.5 kt > kn and the tangential mode rules.
    ContactLaw law = grain();
    law.damping_normal = 0.2;
    law.damping_tangential = 0.1;
    const double kn = kPi / 3.0 * 2650.0 * pWaveSpeed(law) * pWaveSpeed(law) * r;
    const double kt = kPi / 3.0 * 2650.0 * sWaveSpeed(law) * sWaveSpeed(law) * r;
    ASSERT_GT(3.5 * kt, kn);
    EXPECT_NEAR(stableTimeStep(law, {r, r}, {m, m}) / expectedStableStep(kn, kt, m_eff, 0.2), 1.0,
                kFormulaRelTol);
  }
  {
    // Direct rule with a soft tangential spring: the normal mode rules; undamped dt = 2/omega.
    ContactLaw law = test::directLaw(1.0e4, 1.0e3);
    EXPECT_NEAR(stableTimeStep(law, {r}, {m}) / (2.0 / std::sqrt(1.0e4 / m_eff)), 1.0,
                kFormulaRelTol);
  }
  {
    // Per-mass damping: zeta = gamma * m_eff / (2 sqrt(m_eff kn)).
    ContactLaw law = test::directLaw(634.0, 2.0 / 7.0 * 634.0);
    law.damping = DampingRule::kPerMass;
    law.damping_normal = 4605.0;
    law.damping_tangential = 2302.5;
    const double zeta = 4605.0 * m_eff / (2.0 * std::sqrt(m_eff * 634.0));
    EXPECT_NEAR(stableTimeStep(law, {r}, {m}) /
                    expectedStableStep(634.0, 2.0 / 7.0 * 634.0, m_eff, zeta),
                1.0, kFormulaRelTol);
  }
  {
    // The lightest particle decides.
    ContactLaw law = test::directLaw(1.0e4, 1.0e3);
    const double r_small = 0.5e-3;
    const double m_small = test::sphereMass(r_small, 2650.0);
    EXPECT_NEAR(stableTimeStep(law, {r, r_small, 2.0 * r}, {m, m_small, 8.0 * m}) /
                    (2.0 / std::sqrt(1.0e4 / (0.5 * m_small))),
                1.0, kFormulaRelTol);
  }
}

// The bound is the real one. A pair cannot be held together (contacts never pull), so the
// check uses a sphere squeezed between two walls: its normal mode has omega^2 = 2 k_w / m and,
// with critical-fraction dashpots zeta on both walls, a damping ratio sqrt(2) zeta. Velocity
// Verlet with the dashpot fed the half-step velocity (as step() does) has the amplification
// matrix [[1 - 2 z W, -W], [W (1 - 2 z W), 1 - W^2]], W = omega dt, whose spectral radius
// crosses 1 exactly at W = 2 (sqrt(1 + z^2) - z). 2 % below it the motion stays bounded, 2 %
// above it grows by >= 1.19 per step (computed from the same matrix), so a peak energy of 100
// times the initial one separates the two cases within a few dozen steps.
TEST(StableTimeStep, VerletBoundIsSharpForAWallSqueezedSphere) {
  constexpr double kBlowUp = 100.0;
  const double r = 1.0e-3;
  const double m = test::sphereMass(r, 2650.0);
  const double k_w = 1.0e4;
  const double omega = std::sqrt(2.0 * k_w / m);
  for (double zeta_mode : {0.0, 0.2}) {
    ContactLaw law = test::directLaw(k_w, 1.0e3);
    law.damping_normal = zeta_mode / std::sqrt(2.0);
    const double limit = 2.0 * (std::sqrt(1.0 + zeta_mode * zeta_mode) - zeta_mode) / omega;
    const auto peakEnergyRatio = [&](double dt) {
      test::Scene s;
      s.model.gravity = Vec3::Zero();
      s.model.contact = law;
      s.model.dt = dt;
      s.model.n_threads = 1;
      s.model.domain.lo = Vec3::Constant(-0.01);
      s.model.domain.hi = Vec3::Constant(0.01);
      const double pre = 1.0e-5;  // overlap on each wall, m
      Wall low, high;
      low.point = Vec3(0.0, 0.0, -r + pre);
      low.normal = Vec3::UnitZ();
      high.point = Vec3(0.0, 0.0, r - pre);
      high.normal = -Vec3::UnitZ();
      s.model.walls = {low, high};
      const double z0 = 1.0e-7;  // initial offset, m
      addParticle(s.state, Vec3(0.0, 0.0, z0), r, 2650.0);
      test::finish(s);
      const double e0 = 0.5 * 2.0 * k_w * z0 * z0;
      double peak = 0.0;
      for (int k = 0; k < 2000; ++k) {
        step(s.model, s.state, s.ws);
        const double z = s.state.x[0].z();
        const double e = 0.5 * m * s.state.v[0].squaredNorm() + 0.5 * 2.0 * k_w * z * z;
        peak = std::max(peak, e / e0);
        if (std::abs(z) > 0.5 * pre) break;  // leaving the linear range: it has blown up
      }
      return peak;
    };
    EXPECT_LT(peakEnergyRatio(0.98 * limit), kBlowUp) << "zeta " << zeta_mode;
    EXPECT_GT(peakEnergyRatio(1.02 * limit), kBlowUp) << "zeta " << zeta_mode;
  }
}

}  // namespace
}  // namespace qs::core
