#include "core/stress.h"

#include <algorithm>
#include <cmath>

namespace qs::core {

namespace {

// The part (0..1) of the segment x + t d, t in [0, 1], inside the region. A periodic axis the
// region spans whole holds every segment; on another periodic axis the segment is taken at the
// image whose midpoint (the contact point, near enough) lies in the domain.
double insideFraction(const Domain& domain, const StressRegion& region, Vec3 x, const Vec3& d) {
  double t0 = 0.0, t1 = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (domain.periodic[a]) {
      const double len = domain.hi[a] - domain.lo[a];
      if (region.lo[a] <= domain.lo[a] && region.hi[a] >= domain.hi[a]) continue;
      const double mid = x[a] + 0.5 * d[a];
      x[a] -= len * std::floor((mid - domain.lo[a]) / len);
    }
    if (d[a] == 0.0) {
      if (x[a] < region.lo[a] || x[a] > region.hi[a]) return 0.0;
      continue;
    }
    const double ta = (region.lo[a] - x[a]) / d[a], tb = (region.hi[a] - x[a]) / d[a];
    t0 = std::max(t0, std::min(ta, tb));
    t1 = std::min(t1, std::max(ta, tb));
  }
  return std::max(0.0, t1 - t0);
}

}  // namespace

Mat3 contactStress(const Model& model, const State& state, const Workspace& ws,
                   const StressRegion& region) {
  Mat3 sum = Mat3::Zero();
  const ContactList& cl = state.contacts;
  if (ws.pair_touching.size() != cl.size() || ws.pair.size() < cl.size()) return sum;
  const PeriodicImage box(model.domain);
  for (std::size_t i = 0; i + 1 < cl.offset.size(); ++i) {
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      if (!ws.pair_touching[p]) continue;
      const std::uint32_t j = cl.partner[p];
      const Vec3 d = box.image(state.x[j] - state.x[i]);
      const double part = insideFraction(model.domain, region, state.x[i], d);
      if (part > 0.0) sum -= part * (ws.pair[ws.pair_slot[p]].force * d.transpose());
    }
  }
  const double v = region.volume();
  return v > 0.0 ? Mat3(sum / v) : Mat3::Zero();
}

double wallContactForce(const Model& model, const State& state, std::size_t k, std::size_t i) {
  const Wall& wall = model.walls[k];
  const double r = state.radius[i];
  const double s = (state.x[i] - wall.pointAt(state.time)).dot(wall.normal);
  if (s >= r) return 0.0;
  const ContactLaw& law = model.contact;
  const Vec3 n = -wall.normal;  // from the element towards the wall
  const Vec3 vr = wall.velocity - (state.v[i] + state.w[i].cross(s * n));
  const double k_n = normalStiffness(law, r, 0.0);
  const double m = state.mass[i];
  const double c_n = law.damping == DampingRule::kCriticalFraction
                         ? 2.0 * law.damping_normal * std::sqrt(m * k_n)
                         : law.damping_normal * m;
  return std::max(0.0, k_n * (r - s) - c_n * vr.dot(n));
}

double wallNormalForce(const Model& model, const State& state, std::size_t k) {
  if (k >= model.walls.size() || !model.walls[k].active) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) sum += wallContactForce(model, state, k, i);
  return sum;
}

void touchingContacts(const Model& model, const State& state, const Workspace& ws,
                      std::vector<ContactForce>& out) {
  out.clear();
  const ContactList& cl = state.contacts;
  if (ws.pair_touching.size() != cl.size() || ws.pair.size() < cl.size()) return;
  const PeriodicImage box(model.domain);
  for (std::size_t i = 0; i + 1 < cl.offset.size(); ++i) {
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      if (!ws.pair_touching[p]) continue;
      const std::uint32_t j = cl.partner[p];
      out.push_back({static_cast<std::uint32_t>(i), j, ws.pair[ws.pair_slot[p]].force,
                     box.image(state.x[j] - state.x[i])});
    }
  }
}

void grainStress(const Model& model, const State& state, const std::vector<ContactForce>& contacts,
                 double solid_fraction, std::vector<Mat3>& out) {
  const std::size_t n = state.size();
  out.assign(n, Mat3::Zero());
  // Moments sum_c f_c (x) (x_c - x_i) first, divided by the volumes at the end.
  for (const ContactForce& c : contacts) {
    if (c.i >= n || c.j >= n) continue;
    const double ri = state.radius[c.i], rj = state.radius[c.j];
    const double share = ri / (ri + rj);
    // On i: force f at share * d; on j: force -f at -(1 - share) * d.
    const Mat3 fd = c.force * c.branch.transpose();
    out[c.i] -= share * fd;
    out[c.j] -= (1.0 - share) * fd;
  }
  for (std::size_t k = 0; k < model.walls.size(); ++k) {
    if (!model.walls[k].active) continue;
    const Vec3& normal = model.walls[k].normal;  // into the domain: the wall pushes along it
    for (std::size_t i = 0; i < n; ++i) {
      const double f = wallContactForce(model, state, k, i);
      if (f <= 0.0) continue;
      const double s = (state.x[i] - model.walls[k].pointAt(state.time)).dot(normal);
      // Force f * normal at the contact point x_i - s * normal.
      out[i] += (f * s) * (normal * normal.transpose());
    }
  }
  const double phi = solid_fraction > 0.0 ? solid_fraction : 1.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = state.radius[i];
    const double v = (4.0 / 3.0) * M_PI * r * r * r / phi;
    out[i] = v > 0.0 ? Mat3(out[i] / v) : Mat3::Zero();
  }
}

Vec3 basePlateForce(const Model& model, const State& state, const Workspace& ws) {
  (void)model;
  Vec3 f = Vec3::Zero();
  const ContactList& cl = state.contacts;
  if (ws.pair_touching.size() != cl.size() || ws.pair.size() < cl.size()) return f;
  for (std::size_t i = 0; i + 1 < cl.offset.size(); ++i) {
    const bool base_i = state.type[i] == ElementType::kBasePlate;
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      if (!ws.pair_touching[p]) continue;
      const bool base_j = state.type[cl.partner[p]] == ElementType::kBasePlate;
      if (base_i == base_j) continue;
      // pair force is the force on i from j; on j it is the opposite.
      const Vec3& fp = ws.pair[ws.pair_slot[p]].force;
      f += base_i ? fp : Vec3(-fp);
    }
  }
  return f;
}

}  // namespace qs::core
