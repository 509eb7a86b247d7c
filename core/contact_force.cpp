#include "core/contact_force.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/d3.h"
#include "core/integrate.h"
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

// How a pair pass visits the pairs: every candidate; every candidate, filtering the near list
// (Workspace::near_pair) on the way; or only the near list's.
enum class PassMode { kEvery, kFilter, kNear };

// f(mode) with the pass's way as a compile-time constant (std::integral_constant), so each way
// compiles to a loop of its own.
template <class F>
[[gnu::always_inline]] inline void inMode(bool near, bool filter, F&& f) {
  if (near) {
    f(std::integral_constant<PassMode, PassMode::kNear>{});
  } else if (filter) {
    f(std::integral_constant<PassMode, PassMode::kFilter>{});
  } else {
    f(std::integral_constant<PassMode, PassMode::kEvery>{});
  }
}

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

// The contact law over a batch of touching pairs, lane by lane: contactForce and the pair pass's
// geometry written without branches (both sides of each choice computed, one kept), so the loop
// runs in SIMD lanes. Each lane does the same operations in the same order as the scalar code,
// so the results are the same bits. (Unused sides may divide by zero; their infinities are
// never kept.)
template <StiffnessRule kStiff, DampingRule kDamp>
[[gnu::target_clones("avx512f", "avx2", "default")]] void contactLanes(const Constants<kStiff, kDamp>& law, double mu, double dt, int count,
                  PairBatch& b) {
#pragma omp simd
  for (int k = 0; k < count; ++k) {
    const D3 d = {b.dx[k], b.dy[k], b.dz[k]};
    const double ri = b.ri[k], rj = b.rj[k], rsum = ri + rj;
    const double dist = std::sqrt(b.dist2[k]);
    const double inv_dist = 1.0 / dist;
    const D3 nrm = inv_dist * d;
    // Contact point on the line of centres where the two spheres' surfaces intersect:
    // a_i + a_j = dist, which makes the pair's moments conserve angular momentum exactly.
    const double a_i = 0.5 * (dist + (ri - rj) * rsum * inv_dist);
    const double a_j = dist - a_i;
    const D3 vi = {b.vix[k], b.viy[k], b.viz[k]}, wi = {b.wix[k], b.wiy[k], b.wiz[k]};
    const D3 vj = {b.vjx[k], b.vjy[k], b.vjz[k]}, wj = {b.wjx[k], b.wjy[k], b.wjz[k]};
    const D3 vr = (vj - cross(wj, a_j * nrm)) - (vi + cross(wi, a_i * nrm));
    const double mi = b.mi[k], mj = b.mj[k];
    const double m_eff = mi * mj / (mi + mj);
    double k_n, k_t, c_n, c_t;
    law.eval(2.0 * ri * rj / rsum, m_eff, k_n, k_t, c_n, c_t);
    // contactForce (above), branch-free.
    const double vn = dot(vr, nrm);
    const D3 vt = vr - vn * nrm;
    double fn = k_n * (rsum - dist) - c_n * vn;
    fn = fn < 0.0 ? 0.0 : fn;
    D3 xi = {b.sx[k], b.sy[k], b.sz[k]};
    const double xi2 = dot(xi, xi);
    const D3 xr = xi - dot(xi, nrm) * nrm;
    const double now2 = dot(xr, xr);
    const D3 xs = std::sqrt(xi2 / now2) * xr;
    const bool rotate = xi2 > 0.0, rescale = now2 > 0.0;
    xi.x = rotate ? (rescale ? xs.x : xr.x) : xi.x;
    xi.y = rotate ? (rescale ? xs.y : xr.y) : xi.y;
    xi.z = rotate ? (rescale ? xs.z : xr.z) : xi.z;
    xi += dt * vt;
    D3 ft = k_t * xi + c_t * vt;
    const double ft2 = dot(ft, ft);
    const double cap = mu * fn;
    const bool slide = ft2 > cap * cap;
    const D3 fc = (cap / std::sqrt(ft2)) * ft;
    ft.x = slide ? fc.x : ft.x;
    ft.y = slide ? fc.y : ft.y;
    ft.z = slide ? fc.z : ft.z;
    const D3 xc = (1.0 / k_t) * (ft - c_t * vt);
    b.sx[k] = slide ? xc.x : xi.x;
    b.sy[k] = slide ? xc.y : xi.y;
    b.sz[k] = slide ? xc.z : xi.z;
    const D3 f = ft - fn * nrm;
    const D3 t = cross(nrm, f);
    b.fx[k] = f.x, b.fy[k] = f.y, b.fz[k] = f.z;
    b.tx[k] = t.x, b.ty[k] = t.y, b.tz[k] = t.z;
    b.ai[k] = a_i, b.aj[k] = a_j;
  }
}

template <StiffnessRule kStiff, DampingRule kDamp>
void contactForcesImpl(const Model& model, State& state, Workspace& ws, SideTask side,
                       void* context) {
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
  // (The drift has done it when it ran just before: kickDrift with the workspace.)
  if (!ws.handoff.partners_packed) {
    ws.packed_position.resize(n);
    ws.packed_motion.resize(n);
    PackedPosition* pp = ws.packed_position.data();
    PackedMotion* pm = ws.packed_motion.data();
#pragma omp parallel for schedule(static) num_threads(nt)
    for (std::size_t i = 0; i < n; ++i) packPartner(pp, pm, i, x[i], rad[i], v[i], mass[i], w[i]);
  }
  ws.handoff.partners_packed = false;
  const PackedPosition* pp = ws.packed_position.data();
  const PackedMotion* pm = ws.packed_motion.data();
  const std::uint32_t* slot = ws.pair_slot.data();

  // Pass 1: every candidate pair (i, j > i) of row i. Each thread takes blocks of rows (its
  // own share first, then what the other has not reached: BlockDealer) and gathers their
  // touching pairs into a batch (PairBatch), in row order; the contact law then runs over the
  // batch in SIMD lanes (contactLanes) and the results are scattered back: row i sums what its
  // pairs put on i (ascending j) into State::force/torque, what they put on j goes to the pair's
  // own slot. The sums keep their order, so the bits do not depend on the batching, the thread
  // count or which thread ran a block. Rows visit only their pairs on the near list while it
  // holds (Workspace::near_pair), and the gather only its listed pairs: every touching pair is
  // on it, in the same order, so the bits are those of visiting every candidate.
  if (ws.pair_batch.size() < static_cast<std::size_t>(nt)) ws.pair_batch.resize(nt);
  constexpr std::uint32_t kAhead = 12;
  // The near list (Workspace::near_pair) when the drift found every particle within its gap;
  // otherwise every candidate pair, filtering a new near list on the way.
  const bool near = ws.near_on && ws.near_ready && ws.handoff.near_checked && !ws.handoff.near_exceeded;
  const bool filter = ws.near_on && !near && model.skin > 0.0;
  if (!ws.near_on) ws.near_ready = false;
  if (near) {
    ++ws.near_age;
    ++ws.n_near_passes;
  } else if (filter) {
    // The gap adapts to how long the last list lasted: a list that lasts a few steps costs a
    // full pass each time, one that lasts long could be tighter.
    const double widest = model.skin, tightest = model.skin / 16.0;
    if (ws.near_gap <= 0.0) {
      ws.near_gap = model.skin / 8.0;
    } else if (ws.handoff.near_checked && ws.handoff.near_exceeded) {
      if (ws.near_age < 8) ws.near_gap = std::min(2.0 * ws.near_gap, widest);
      if (ws.near_age > 64) ws.near_gap = std::max(0.5 * ws.near_gap, tightest);
    }
    // Zeros where no pair was filtered yet: the look-ahead reads only pairs of this list.
    if (ws.near_pair.size() != cl.size() + kAhead) ws.near_pair.assign(cl.size() + kAhead, 0);
    ws.near_count.resize(n);
    ws.x_near.resize(n);
    ws.pair_near.resize(cl.size());
    ws.rev_near.resize(cl.size());
    ws.rev_near_count.resize(n);
    ws.near_age = 0;
    ++ws.n_near_filters;
  }
  ws.handoff.near_checked = false;
  const double near_gap = ws.near_gap;
  std::uint32_t* const near_pair = ws.near_pair.data();
  std::uint32_t* const near_count = ws.near_count.data();
  Vec3* const x_near = ws.x_near.data();
  std::uint8_t* const pair_near = ws.pair_near.data();
  const int n_blocks = particleBlocks(n);
  BlockDealer& rows = ws.pair_rows;
  BlockDealer& gathers = ws.pair_gathers;
  rows.reset(n_blocks);
  gathers.reset(n_blocks);
#pragma omp parallel num_threads(nt)
  {
    const int tid = omp_get_thread_num();
    if (tid == 0 && side != nullptr) side(context);  // the others deal its share meanwhile
    PairBatch& b = ws.pair_batch[tid];
    // Local copies: the batch stores would otherwise make the compiler reload them.
    const std::uint32_t* const offset = cl.offset.data();
    const std::uint32_t* const partner = cl.partner.data();
    Vec3* const spring = cl.spring.data();
    std::uint8_t* const was_touching = ws.pair_touching.data();
    PairResult* const result = ws.pair.data();
    Vec3* const force = state.force.data();
    Vec3* const torque = state.torque.data();
    const std::uint32_t n_pairs = static_cast<std::uint32_t>(cl.size());
    int count = 0;
    const auto flush = [&] {
      for (int k = 0; k < count; ++k) {
        const std::uint32_t i = b.row[k], j = b.partner[k];
        b.mi[k] = pm[i].m;
        b.mj[k] = pm[j].m;
        b.vix[k] = pm[i].vx, b.viy[k] = pm[i].vy, b.viz[k] = pm[i].vz;
        b.wix[k] = pm[i].wx, b.wiy[k] = pm[i].wy, b.wiz[k] = pm[i].wz;
        b.vjx[k] = pm[j].vx, b.vjy[k] = pm[j].vy, b.vjz[k] = pm[j].vz;
        b.wjx[k] = pm[j].wx, b.wjy[k] = pm[j].wy, b.wjz[k] = pm[j].wz;
        const Vec3& sp = spring[b.pair[k]];
        b.sx[k] = sp[0], b.sy[k] = sp[1], b.sz[k] = sp[2];
      }
      contactLanes(law, mu, dt, count, b);
      for (int k = 0; k < count; ++k) {
        const std::uint32_t p = b.pair[k], i = b.row[k];
        Vec3& sp = spring[p];
        sp[0] = b.sx[k], sp[1] = b.sy[k], sp[2] = b.sz[k];
        const D3 f = {b.fx[k], b.fy[k], b.fz[k]};
        const D3 t = {b.tx[k], b.ty[k], b.tz[k]};
        PairResult& out = result[slot[p]];
        store(out.force, f);
        store(out.torque_j, b.aj[k] * t);
        was_touching[p] = 1;
        store(force[i], load(force[i]) + f);
        store(torque[i], load(torque[i]) + b.ai[k] * t);
      }
      count = 0;
    };
    // Candidate pair p of row i: the overlap test, the pair into the batch if touching, the end
    // of its history if it came apart. Returns whether it lies within the near gap.
    const auto visit = [&](std::uint32_t p, std::size_t i, const D3& xpos,
                            double ri) __attribute__((always_inline)) {
      const std::uint32_t j = partner[p];
      const PackedPosition& pj = pp[j];
      const D3 d = image(box, D3{pj.x, pj.y, pj.z} - xpos);
      const double rsum = ri + pj.r;
      const double dist2 = dot(d, d);
      const int touching = dist2 < rsum * rsum ? 1 : 0;
      // What the flush will read of j and write of the pair, fetched now (the result slot is
      // far from the last one: without this the flush waits on it).
      __builtin_prefetch(&pm[j]);
      __builtin_prefetch(&result[slot[p]], 1);
      // Written whatever the test says; kept only if touching (no branch to mispredict).
      b.pair[count] = p, b.row[count] = static_cast<std::uint32_t>(i), b.partner[count] = j;
      b.dx[count] = d.x, b.dy[count] = d.y, b.dz[count] = d.z, b.dist2[count] = dist2;
      b.ri[count] = ri, b.rj[count] = pj.r;
      if (was_touching[p] > touching) {
        // Came apart: the spring history ends (it is already zero if it was not touching),
        // and the pair gives the gather zeros. (One rarely taken branch.)
        spring[p].setZero();
        was_touching[p] = 0;
        PairResult& out = result[slot[p]];
        out.force.setZero();
        out.torque_j.setZero();
      }
      count += touching;
      if (count == PairBatch::kCapacity) flush();
      const double reach = rsum + near_gap;
      return dist2 < reach * reach ? 1u : 0u;
    };
    // A block of rows, one loop per way (kMode: every candidate, every one filtering the near
    // list, or the near list), so each way's loop carries only its own work.
    const auto rowBlock = [&](int block, auto mode) __attribute__((always_inline)) {
      constexpr PassMode kMode = decltype(mode)::value;
      const std::size_t end = blockBegin(n, n_blocks, block + 1);
      for (std::size_t i = blockBegin(n, n_blocks, block); i < end; ++i) {
        force[i].setZero();
        torque[i].setZero();
        const PackedPosition& pi = pp[i];
        const D3 xpos = {pi.x, pi.y, pi.z};
        const double ri = pi.r;
        const std::uint32_t begin = offset[i];
        if constexpr (kMode == PassMode::kNear) {
          const std::uint32_t* const np = near_pair + begin;
          const std::uint32_t m = near_count[i];
          for (std::uint32_t k = 0; k < m; ++k) {
            // The overlap test's partner a few pairs on (a miss for a partner the other core
            // drifted, or one out of cache), fetched now. (near_pair is padded for it.)
            __builtin_prefetch(&pp[partner[np[k + kAhead]]]);
            visit(np[k], i, xpos, ri);
          }
        } else {
          std::uint32_t m = 0;
          for (std::uint32_t p = begin; p < offset[i + 1]; ++p) {
            __builtin_prefetch(&pp[partner[p + kAhead < n_pairs ? p + kAhead : p]]);
            const std::uint32_t within = visit(p, i, xpos, ri);
            if constexpr (kMode == PassMode::kFilter) {
              near_pair[begin + m] = p;  // kept only if within (no branch to mispredict)
              m += within;
              pair_near[p] = static_cast<std::uint8_t>(within);
            }
          }
          if constexpr (kMode == PassMode::kFilter) {
            near_count[i] = m;
            x_near[i] = Vec3(xpos.x, xpos.y, xpos.z);
          }
        }
      }
    };
    rows.run([&](int block) __attribute__((always_inline)) {
      inMode(near, filter,
             [&](auto mode) __attribute__((always_inline)) { rowBlock(block, mode); });
    });
    flush();
  }

  // Pass 2: per particle, add the pairs (j < i, ascending j, at their reverse positions), then
  // the walls. Every sum runs in a fixed order: the same bits for any thread count.
  const std::size_t n_walls = model.walls.size();
  const bool finish = ws.handoff.finish_elements && !model.fluid.enabled;
  const auto gatherBlock = [&](int block, auto mode) __attribute__((always_inline)) {
    constexpr PassMode kMode = decltype(mode)::value;
    const std::size_t end = blockBegin(n, n_blocks, block + 1);
    for (std::size_t i = blockBegin(n, n_blocks, block); i < end; ++i) {
      D3 f = load(state.force[i]);
      D3 t = load(state.torque[i]);
      // Contiguous: the pairs (j < i) sit at their reverse positions, zero where not touching.
      // Sums that start from +0 never hold -0, so adding an exact zero changes no bit: skipping
      // the pairs off the near list (none of them touching) equals adding them.
      const PairResult* rp = ws.pair.data();
      const std::uint32_t rev_begin = ws.rev_offset[i];
      if constexpr (kMode == PassMode::kNear) {
        const std::uint32_t* const rq = ws.rev_near.data() + rev_begin;
        for (std::uint32_t k = 0; k < ws.rev_near_count[i]; ++k) {
          f -= load(rp[rq[k]].force);
          t += load(rp[rq[k]].torque_j);
        }
      } else {
        std::uint32_t m = 0;
        for (std::uint32_t q = rev_begin; q < ws.rev_offset[i + 1]; ++q) {
          f -= load(rp[q].force);
          t += load(rp[q].torque_j);
          if constexpr (kMode == PassMode::kFilter) {
            ws.rev_near[rev_begin + m] = q;  // kept only if listed (no branch)
            m += ws.pair_near[ws.rev_pair[q]];
          }
        }
        if constexpr (kMode == PassMode::kFilter) ws.rev_near_count[i] = m;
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
    // The contacts are the last force (no water): the block's elements end their step here.
    if (finish) finishElements(model, ws.handoff.inputs, state, blockBegin(n, n_blocks, block), end);
  };
#pragma omp parallel num_threads(nt)
  gathers.run([&](int block) __attribute__((always_inline)) {
    inMode(near, filter,
           [&](auto mode) __attribute__((always_inline)) { gatherBlock(block, mode); });
  });
  ws.handoff.elements_finished = finish;
  if (filter) ws.near_ready = true;
}

}  // namespace

void computeContactForces(const Model& model, State& state, Workspace& ws) {
  computeContactForces(model, state, ws, nullptr, nullptr);
}

void computeContactForces(const Model& model, State& state, Workspace& ws, SideTask side,
                          void* context) {
  const ContactLaw& law = model.contact;
  const bool wave = law.stiffness == StiffnessRule::kWave;
  const bool crit = law.damping == DampingRule::kCriticalFraction;
  if (wave && crit) {
    contactForcesImpl<StiffnessRule::kWave, DampingRule::kCriticalFraction>(model, state, ws, side,
                                                                           context);
  } else if (wave) {
    contactForcesImpl<StiffnessRule::kWave, DampingRule::kPerMass>(model, state, ws, side, context);
  } else if (crit) {
    contactForcesImpl<StiffnessRule::kDirect, DampingRule::kCriticalFraction>(model, state, ws,
                                                                             side, context);
  } else {
    contactForcesImpl<StiffnessRule::kDirect, DampingRule::kPerMass>(model, state, ws, side,
                                                                    context);
  }
}

}  // namespace qs::core
