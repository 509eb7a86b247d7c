#include "core/contact_force.h"

#include <cmath>

#include "core/d3.h"
#include "core/parallel.h"

namespace qs::core {

namespace {

// Spring and dashpot constants of one contact, by the model's rules (contact_law.h).
template <StiffnessRule kStiff, DampingRule kDamp>
struct Constants {
  double kn_per_r, kt_per_r;  // kWave
  double kn, kt;              // kDirect
  double dn, dt;              // zeta or gamma
  double t_over_n;            // kCriticalFraction: c_t / c_n

  explicit Constants(const ContactLaw& law)
      : kn_per_r(normalStiffnessPerRadius(law)),
        kt_per_r(tangentialStiffnessPerRadius(law)),
        kn(law.kn),
        kt(law.kt),
        dn(law.damping_normal),
        dt(law.damping_tangential),
        t_over_n(law.damping_normal > 0.0
                     ? law.damping_tangential / law.damping_normal *
                           std::sqrt(tangentialStiffness(law, 1.0, 1.0) /
                                     normalStiffness(law, 1.0, 1.0))
                     : 0.0) {}

  // rbar = 2 r_i r_j / (r_i + r_j) (2 r_i for a wall); m_eff reduced mass.
  void eval(double rbar, double m_eff, double& k_n, double& k_t, double& c_n,
            double& c_t) const {
    if constexpr (kStiff == StiffnessRule::kWave) {
      k_n = kn_per_r * rbar;
      k_t = kt_per_r * rbar;
    } else {
      k_n = kn;
      k_t = kt;
    }
    if constexpr (kDamp == DampingRule::kCriticalFraction) {
      // c_t/c_n = (zeta_t/zeta_n)*sqrt(k_t/k_n) is the same for every pair: one root per contact.
      c_n = 2.0 * dn * std::sqrt(m_eff * k_n);
      c_t = c_n * t_over_n;
    } else {
      c_n = dn * m_eff;
      c_t = dt * m_eff;
    }
  }
};

// Shortest periodic image of a separation (see minimumImage in domain.h).
[[gnu::always_inline]] inline D3 image(const PeriodicImage& box, D3 d) {
  double* c[3] = {&d.x, &d.y, &d.z};
  for (int a = 0; a < 3; ++a) {
    if (!box.periodic[a]) continue;
    if (*c[a] > box.half[a]) {
      *c[a] -= box.len[a];
    } else if (*c[a] < -box.half[a]) {
      *c[a] += box.len[a];
    }
  }
  return d;
}

// The contact law at one contact. n is the unit normal from the particle towards the other body,
// vr the velocity of the other body relative to the particle at the contact point, delta > 0 the
// overlap, xi the tangential spring (updated in place). Returns the force on the particle.
[[gnu::always_inline]] inline D3 contactForce(const D3& n, const D3& vr, double delta, double k_n,
                                              double k_t, double c_n, double c_t, double mu,
                                              double dt, D3& xi) {
  const double vn = dot(vr, n);
  const D3 vt = vr - vn * n;
  // Normal: spring + dashpot, never pulling.
  double fn = k_n * delta - c_n * vn;
  if (fn < 0.0) fn = 0.0;
  // Tangential: rotate the stored spring onto the current contact plane keeping its length,
  // then add this step's tangential displacement.
  const double xi2 = dot(xi, xi);
  if (xi2 > 0.0) {
    xi -= dot(xi, n) * n;
    const double now2 = dot(xi, xi);
    if (now2 > 0.0) xi = std::sqrt(xi2 / now2) * xi;
  }
  xi += dt * vt;
  D3 ft = k_t * xi + c_t * vt;
  // Coulomb slider: cap |ft| at mu*fn; the spring keeps only what the cap allows.
  const double ft2 = dot(ft, ft);
  const double cap = mu * fn;
  if (ft2 > cap * cap) {
    ft = (cap / std::sqrt(ft2)) * ft;
    xi = (1.0 / k_t) * (ft - c_t * vt);
  }
  return ft - fn * n;
}

template <StiffnessRule kStiff, DampingRule kDamp>
void contactForcesImpl(const Model& model, State& state, Workspace& ws) {
  const Constants<kStiff, kDamp> law(model.contact);
  const double mu = model.contact.friction;
  const double mu_wall = model.contact.wall_friction;
  const double dt = model.dt;
  const std::size_t n = state.size();
  const int nt = threadCount(model);
  ContactList& cl = state.contacts;
  const Vec3* x = state.x.data();
  const Vec3* v = state.v.data();
  const Vec3* w = state.w.data();
  const double* rad = state.radius.data();
  const double* mass = state.mass.data();
  const PeriodicImage box(model.domain);

  // Pack what the pair pass reads of partner j into two cache-friendly records.
  ws.packed_position.resize(n);
  ws.packed_motion.resize(n);
  PackedPosition* pp = ws.packed_position.data();
  PackedMotion* pm = ws.packed_motion.data();
  const std::uint32_t* slot = ws.pair_slot.data();
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    pp[i] = {x[i][0], x[i][1], x[i][2], rad[i]};
    pm[i] = {v[i][0], v[i][1], v[i][2], mass[i], w[i][0], w[i][1], w[i][2], 0.0};
  }

  // Pass 1: every candidate pair (i, j > i) of row i. Row i sums what its pairs put on i
  // (ascending j) into State::force/torque; what they put on j goes to the pair's own slot.
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    D3 f_i = {0.0, 0.0, 0.0};
    D3 t_i = {0.0, 0.0, 0.0};
    const D3 xpos = load(x[i]);
    const D3 vi = load(v[i]);
    const D3 wi = load(w[i]);
    const double ri = rad[i];
    const double mi = mass[i];
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      const std::uint32_t j = cl.partner[p];
      const PackedPosition& pj = pp[j];
      const D3 d = image(box, D3{pj.x, pj.y, pj.z} - xpos);
      const double rj = pj.r;
      const double rsum = ri + rj;
      const double dist2 = dot(d, d);
      if (dist2 >= rsum * rsum) {
        // Not touching: the spring history ends (it is already zero if it was not touching),
        // and the pair gives the gather zeros.
        if (ws.pair_touching[p]) {
          cl.spring[p].setZero();
          ws.pair_touching[p] = 0;
          PairResult& out = ws.pair[slot[p]];
          out.force.setZero();
          out.torque_j.setZero();
        }
        continue;
      }
      const double dist = std::sqrt(dist2);
      const double inv_dist = 1.0 / dist;
      const D3 nrm = inv_dist * d;
      // Contact point on the line of centres where the two spheres' surfaces intersect:
      // a_i + a_j = dist, which makes the pair's moments conserve angular momentum exactly.
      const double a_i = 0.5 * (dist + (ri - rj) * rsum * inv_dist);
      const double a_j = dist - a_i;
      const PackedMotion& mj = pm[j];
      const D3 vr = (D3{mj.vx, mj.vy, mj.vz} - cross(D3{mj.wx, mj.wy, mj.wz}, a_j * nrm)) -
                    (vi + cross(wi, a_i * nrm));
      const double m_eff = mi * mj.m / (mi + mj.m);
      double k_n, k_t, c_n, c_t;
      law.eval(2.0 * ri * rj / rsum, m_eff, k_n, k_t, c_n, c_t);
      D3 spring = load(cl.spring[p]);
      const D3 f = contactForce(nrm, vr, rsum - dist, k_n, k_t, c_n, c_t, mu, dt, spring);
      store(cl.spring[p], spring);
      const D3 t = cross(nrm, f);
      f_i += f;
      t_i += a_i * t;
      PairResult& out = ws.pair[slot[p]];
      store(out.force, f);
      store(out.torque_j, a_j * t);
      ws.pair_touching[p] = 1;
    }
    store(state.force[i], f_i);
    store(state.torque[i], t_i);
  }

  // Pass 2: per particle, add the pairs (j < i, ascending j, at their reverse positions), then
  // the walls. Every sum runs in a fixed order: the same bits for any thread count.
  const std::size_t n_walls = model.walls.size();
#pragma omp parallel for schedule(static) num_threads(nt)
  for (std::size_t i = 0; i < n; ++i) {
    D3 f = load(state.force[i]);
    D3 t = load(state.torque[i]);
    // Contiguous: the pairs (j < i) sit at their reverse positions, zero where not touching
    // (adding an exact zero changes no bit, so this equals skipping them).
    const PairResult* rp = ws.pair.data();
    for (std::uint32_t q = ws.rev_offset[i]; q < ws.rev_offset[i + 1]; ++q) {
      f -= load(rp[q].force);
      t += load(rp[q].torque_j);
    }
    for (std::size_t k = 0; k < n_walls; ++k) {
      const Wall& wall = model.walls[k];
      Vec3& xi = state.wall_spring[k * n + i];
      const double s = (x[i] - wall.pointAt(state.time)).dot(wall.normal);
      if (!wall.active || s >= rad[i]) {
        if (xi[0] != 0.0 || xi[1] != 0.0 || xi[2] != 0.0) xi.setZero();
        continue;
      }
      const D3 nrm = -load(wall.normal);
      const double a = s;  // lever arm: centre to the wall plane
      const D3 vr = load(wall.velocity) - (load(v[i]) + cross(load(w[i]), a * nrm));
      double k_n, k_t, c_n, c_t;
      law.eval(2.0 * rad[i], mass[i], k_n, k_t, c_n, c_t);
      D3 spring = load(xi);
      const D3 fw = contactForce(nrm, vr, rad[i] - s, k_n, k_t, c_n, c_t, mu_wall, dt, spring);
      store(xi, spring);
      f += fw;
      t += a * cross(nrm, fw);
    }
    store(state.force[i], f);
    store(state.torque[i], t);
  }
}

}  // namespace

void computeContactForces(const Model& model, State& state, Workspace& ws) {
  const ContactLaw& law = model.contact;
  const bool wave = law.stiffness == StiffnessRule::kWave;
  const bool crit = law.damping == DampingRule::kCriticalFraction;
  if (wave && crit) {
    contactForcesImpl<StiffnessRule::kWave, DampingRule::kCriticalFraction>(model, state, ws);
  } else if (wave) {
    contactForcesImpl<StiffnessRule::kWave, DampingRule::kPerMass>(model, state, ws);
  } else if (crit) {
    contactForcesImpl<StiffnessRule::kDirect, DampingRule::kCriticalFraction>(model, state, ws);
  } else {
    contactForcesImpl<StiffnessRule::kDirect, DampingRule::kPerMass>(model, state, ws);
  }
}

}  // namespace qs::core
