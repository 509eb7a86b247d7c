// The contact law: linear normal spring + dashpot (no tension), incremental tangential spring +
// dashpot with a Coulomb slider (Cundall & Strack 1979; seed paper Fig. 2).
//
// Stiffness comes either from 1-D wave propagation theory (the seed's choice) or is given
// directly (kn, kt in N/m, as LAMMPS's gran/hooke/history takes it). Damping is either a fraction
// of critical damping or a rate per effective mass (LAMMPS's gamma_n, gamma_t in 1/s).
//
// Wave-propagation stiffness. A 1-D chain of spheres of mass m at spacing d joined by springs k
// carries long waves at c = d*sqrt(k/m). Asking the chain to carry the grain material's P wave
// (c = V_p) gives, with m = rho*(4/3)*pi*r^3 and d = 2r,
//     k_n = m*V_p^2/d^2 = (pi/3)*rho*V_p^2*r,
// and the S wave likewise gives k_t = (pi/3)*rho*V_s^2*r, where for an elastic solid of Young's
// modulus E and Poisson's ratio nu
//     V_p^2 = E*(1-nu) / (rho*(1+nu)*(1-2nu)),   V_s^2 = E / (2*rho*(1+nu)).
// Each sphere contributes a half-spring 2k; two unequal spheres in series give
//     k = (pi/3)*rho*V^2 * rbar,   rbar = 2*r_i*r_j/(r_i + r_j),
// and a sphere against a rigid wall (r_j -> infinity) gives rbar = 2*r_i.
//
// Damping as a fraction zeta of critical for the pair's relative motion:
//     c = 2*zeta*sqrt(m_eff*k),  m_eff = m_i*m_j/(m_i+m_j)  (m_i against a wall),
// so that the normal restitution of a pair is e = exp(-pi*zeta/sqrt(1-zeta^2)).
#pragma once

#include <vector>

namespace qs::core {

enum class StiffnessRule {
  kWave,    // k from the grain material's wave speeds (above)
  kDirect,  // k_n, k_t given in N/m
};

enum class DampingRule {
  kCriticalFraction,  // c = 2*zeta*sqrt(m_eff*k)
  kPerMass,           // c = gamma*m_eff (LAMMPS gran/hooke/history)
};

struct ContactLaw {
  StiffnessRule stiffness = StiffnessRule::kWave;
  DampingRule damping = DampingRule::kCriticalFraction;

  // kWave: the grain material.
  double youngs_modulus = 7.0e7;  // E of the grain material used for the wave speeds, Pa
  double poisson_ratio = 0.25;    // nu, -
  double grain_density = 2650.0;  // rho used for the wave speeds, kg/m^3

  // kDirect.
  double kn = 1.0e4;  // normal spring, N/m
  double kt = 2.5e3;  // tangential spring, N/m

  // kCriticalFraction: zeta_n, zeta_t (-). kPerMass: gamma_n, gamma_t (1/s).
  double damping_normal = 0.2;
  double damping_tangential = 0.2;

  double friction = 0.5;       // Coulomb coefficient between particles, -
  double wall_friction = 0.5;  // Coulomb coefficient particle-wall, -
};

// P- and S-wave speeds of the grain material, m/s.
double pWaveSpeed(const ContactLaw& law);
double sWaveSpeed(const ContactLaw& law);

// Stiffness per unit rbar for the wave rule: k = coefficient * rbar (N/m per m).
double normalStiffnessPerRadius(const ContactLaw& law);
double tangentialStiffnessPerRadius(const ContactLaw& law);

// Normal and tangential spring of a pair of radii r_i, r_j (m); r_j <= 0 means a rigid wall.
double normalStiffness(const ContactLaw& law, double r_i, double r_j);
double tangentialStiffness(const ContactLaw& law, double r_i, double r_j);

// Restitution coefficient <-> critical damping fraction for a linear spring-dashpot.
double restitutionFromDamping(double zeta);
double dampingFromRestitution(double e);

// The largest stable velocity-Verlet step for the stiffest two-body mode of the packing.
// For a pair the relative coordinate oscillates at omega^2 = k/m_eff; the stiffest mode is the
// larger of the normal spring and the tangential spring acting on translation plus rotation
// (omega^2 = 3.5*k_t/m_eff for solid spheres). Verlet is stable for omega*dt < 2 in the undamped
// case; with damping ratio zeta the bound becomes omega*dt < 2*(sqrt(1+zeta^2) - zeta).
// Evaluated for every particle with its own size (pairs of equal spheres and sphere-wall contacts
// give the same omega), the minimum over the packing is returned.
double stableTimeStep(const ContactLaw& law, const std::vector<double>& radius,
                      const std::vector<double>& mass);

}  // namespace qs::core
