#include "core/contact_law.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace qs::core {

double pWaveSpeed(const ContactLaw& law) {
  const double nu = law.poisson_ratio;
  return std::sqrt(law.youngs_modulus * (1.0 - nu) /
                   (law.grain_density * (1.0 + nu) * (1.0 - 2.0 * nu)));
}

double sWaveSpeed(const ContactLaw& law) {
  return std::sqrt(law.youngs_modulus / (2.0 * law.grain_density * (1.0 + law.poisson_ratio)));
}

double normalStiffnessPerRadius(const ContactLaw& law) {
  const double vp = pWaveSpeed(law);
  return std::numbers::pi / 3.0 * law.grain_density * vp * vp;
}

double tangentialStiffnessPerRadius(const ContactLaw& law) {
  const double vs = sWaveSpeed(law);
  return std::numbers::pi / 3.0 * law.grain_density * vs * vs;
}

namespace {
double meanRadius(double r_i, double r_j) {
  return r_j > 0.0 ? 2.0 * r_i * r_j / (r_i + r_j) : 2.0 * r_i;
}
}  // namespace

double normalStiffness(const ContactLaw& law, double r_i, double r_j) {
  if (law.stiffness == StiffnessRule::kDirect) return law.kn;
  return normalStiffnessPerRadius(law) * meanRadius(r_i, r_j);
}

double tangentialStiffness(const ContactLaw& law, double r_i, double r_j) {
  if (law.stiffness == StiffnessRule::kDirect) return law.kt;
  return tangentialStiffnessPerRadius(law) * meanRadius(r_i, r_j);
}

double restitutionFromDamping(double zeta) {
  if (zeta >= 1.0) return 0.0;
  return std::exp(-std::numbers::pi * zeta / std::sqrt(1.0 - zeta * zeta));
}

double dampingFromRestitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

double stableTimeStep(const ContactLaw& law, const std::vector<double>& radius,
                      const std::vector<double>& mass) {
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < radius.size(); ++i) {
    const double r = radius[i];
    const double m_eff = 0.5 * mass[i];  // equal pair; the wall contact gives the same omega
    const double kn = normalStiffness(law, r, r);
    const double kt = tangentialStiffness(law, r, r);
    const double k = std::max(kn, 3.5 * kt);
    double zeta;
    if (law.damping == DampingRule::kCriticalFraction) {
      zeta = std::max(law.damping_normal, law.damping_tangential);
    } else {
      zeta = std::max(law.damping_normal, law.damping_tangential) * m_eff /
             (2.0 * std::sqrt(m_eff * kn));
    }
    const double omega = std::sqrt(k / m_eff);
    dt = std::min(dt, 2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta) / omega);
  }
  return dt;
}

}  // namespace qs::core
