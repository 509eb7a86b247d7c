#include "app/study/physics_checks.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/contact_law.h"
#include "core/model.h"
#include "core/particles.h"
#include "core/pore_model.h"
#include "core/pore_water.h"
#include "core/state.h"
#include "core/step.h"
#include "core/time_step.h"
#include "core/workspace.h"

namespace qs::app {

namespace {

using core::Vec3;
constexpr double kDensity = 2650.0;
constexpr double kG = 9.81;

double sphereMass(double r) { return kDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r; }

void run(core::Model& m, core::State& s, core::Workspace& ws, std::int64_t steps) {
  for (std::int64_t k = 0; k < steps; ++k) core::step(m, s, ws);
}

}  // namespace

ClosedFormCheck freeFall() {
  core::Model m;
  m.domain.lo = Vec3(-0.5, -0.5, 0.0);
  m.domain.hi = Vec3(1.0, 0.5, 1.5);
  m.gravity = Vec3(0.0, 0.0, -kG);
  m.dt = 1.0e-4;
  m.n_threads = 1;
  core::State s;
  const Vec3 x0(0.1, 0.2, 1.0), v0(0.5, -0.25, 2.0);
  core::addParticle(s, x0, 0.05, kDensity);
  s.v[0] = v0;
  core::prepareState(s, 0);
  core::Workspace ws;
  core::evaluateForces(m, s, ws);
  double worst = 0.0;
  for (int k = 1; k <= 5000; ++k) {
    core::step(m, s, ws);
    const double t = k * m.dt;
    worst = std::max(worst, (s.x[0] - (x0 + v0 * t + 0.5 * m.gravity * t * t)).norm());
  }
  return {worst, 0.0};
}

ClosedFormCheck restitution(double zeta) {
  core::ContactLaw law;  // the default grains' wave-theory springs
  law.damping_normal = law.damping_tangential = zeta;
  law.friction = 0.0;
  const double ri = 1.0e-3, rj = 1.5e-3;
  const double mi = sphereMass(ri), mj = sphereMass(rj);
  const double m_eff = mi * mj / (mi + mj);
  const double kn = core::normalStiffness(law, ri, rj);
  const double dt = 2.0e-3 / std::sqrt(kn / m_eff);  // omega dt = 2e-3
  core::Model m;
  m.domain.lo = Vec3::Constant(-0.01);
  m.domain.hi = Vec3::Constant(0.01);
  m.gravity = Vec3::Zero();
  m.contact = law;
  m.dt = dt;
  m.n_threads = 1;
  core::State s;
  const double v = 0.1, gap = 5.0 * v * dt, sep = ri + rj + gap;
  core::addParticle(s, Vec3(-sep * mj / (mi + mj), 0.0, 0.0), ri, kDensity);
  core::addParticle(s, Vec3(sep * mi / (mi + mj), 0.0, 0.0), rj, kDensity);
  s.v[0] = Vec3(v * mj / (mi + mj), 0.0, 0.0);
  s.v[1] = Vec3(-v * mi / (mi + mj), 0.0, 0.0);
  core::prepareState(s, 0);
  core::Workspace ws;
  core::evaluateForces(m, s, ws);
  // Until the pair has separated: a few contact times.
  const std::int64_t steps = static_cast<std::int64_t>(10.0 * std::numbers::pi / 2.0e-3);
  run(m, s, ws, steps);
  const double e = (s.v[1].x() - s.v[0].x()) / v;
  // The no-tension contact ends when k delta + c delta' = 0: tan(wd t) = -2 z s/(1 - 2z^2).
  const double sq = std::sqrt(1.0 - zeta * zeta);
  const double phase = std::numbers::pi - std::atan2(2.0 * zeta * sq, 1.0 - 2.0 * zeta * zeta);
  const double theory = -std::exp(-zeta * phase / sq) * (std::cos(phase) - zeta / sq * std::sin(phase));
  return {e, theory};
}

ClosedFormCheck incline(double theta, double mu) {
  const double r = 1.0e-3;
  core::ContactLaw law;
  law.wall_friction = mu;
  core::Model m;
  m.domain.lo = Vec3(-5.0 * r, -5.0 * r, -5.0 * r);
  m.domain.hi = Vec3(40.0 * r, 5.0 * r, 5.0 * r);
  m.gravity = kG * Vec3(std::sin(theta), 0.0, -std::cos(theta));
  m.contact = law;
  m.dt = 0.1 * core::stableTimeStep(law, {r}, {sphereMass(r)});
  m.n_threads = 1;
  core::Wall floor;
  m.walls = {floor};
  core::State s;
  const double delta = sphereMass(r) * kG * std::cos(theta) / core::normalStiffness(law, r, 0.0);
  core::addParticle(s, Vec3(0.0, 0.0, r - delta), r, kDensity);
  core::prepareState(s, 1);
  core::Workspace ws;
  core::evaluateForces(m, s, ws);
  run(m, s, ws, static_cast<std::int64_t>(2.0e-3 / m.dt));
  const double t0 = s.time, v0 = s.v[0].x();
  run(m, s, ws, static_cast<std::int64_t>(8.0e-3 / m.dt));
  const double a = (s.v[0].x() - v0) / (s.time - t0);
  const bool rolls = std::tan(theta) <= 3.5 * mu;
  const double theory = rolls ? 5.0 / 7.0 * kG * std::sin(theta) : kG * (std::sin(theta) - mu * std::cos(theta));
  return {a, theory};
}

DiffusionCheck diffusion(const std::vector<double>& times) {
  const int nz = 40;
  const double w = 4.0e-3, r = 1.6e-3;
  core::Model m;
  m.domain.lo = Vec3::Zero();
  m.domain.hi = Vec3(w, w, nz * w);
  m.n_threads = 1;
  m.boundary.fixed.fill(true);  // the skeleton does not move
  core::FluidModel& f = m.fluid;
  f.enabled = true;
  f.grid.width = Vec3::Constant(w);
  f.grid.n = core::Vec3i(1, 1, nz);
  f.faces[5].condition = core::FaceCondition::kDrained;
  core::State s;
  for (int l = 0; l < nz; ++l) core::addParticle(s, f.grid.centre(0, 0, l), r, kDensity);
  core::prepareState(s, 0);
  const double porosity = 1.0 - 4.0 / 3.0 * std::numbers::pi * r * r * r / f.grid.cellVolume();
  const double height = nz * w;
  // Water-only storage: c = K E_w / (gamma_w n).
  const double c = f.permeability.z() * f.bulk_modulus / (core::waterUnitWeight(m) * porosity);
  const double h = 2.5e-4 * height * height / c;
  core::Workspace ws;
  core::initFluid(m, s, ws);
  const double u0 = 1.0e4;
  for (int cell = 0; cell < nz; ++cell) core::setCellPressure(f, s.fluid, cell, u0);
  core::resetWaterBalance(s.fluid);
  const auto series = [](double depth, double tv) {
    double u = 0.0;
    for (int k = 0; k < 200; ++k) {
      const double mm = std::numbers::pi * (2 * k + 1) / 2.0;
      u += 2.0 / mm * std::sin(mm * depth) * std::exp(-mm * mm * tv);
    }
    return u;
  };
  DiffusionCheck out;
  std::int64_t done = 0;
  for (double tv : times) {
    const auto target = static_cast<std::int64_t>(std::llround(tv / 2.5e-4));
    for (; done < target; ++done) {
      s.time += h;
      core::computePoreVolumes(m, s, ws);
      core::updatePorePressure(m, s, ws);
    }
    std::vector<double> depth, u, us;
    double err = 0.0, mean = 0.0, mean_series = 0.0;
    for (int l = 0; l < nz; ++l) {
      const double d = (height - (l + 0.5) * w) / height;  // from the drained top
      depth.push_back(d);
      u.push_back(s.fluid.pressure[l] / u0);
      us.push_back(series(d, tv));
      err = std::max(err, std::abs(u.back() - us.back()));
      mean += u.back() / nz;
      mean_series += us.back() / nz;
    }
    out.tv.push_back(tv);
    out.degree.push_back(1.0 - mean);
    out.degree_series.push_back(1.0 - mean_series);
    out.profile_error.push_back(err);
    out.depth.push_back(depth);
    out.u.push_back(u);
    out.u_series.push_back(us);
  }
  return out;
}

}  // namespace qs::app
