#include "core/particles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <utility>

namespace qs::core {

void addParticle(State& state, const Vec3& x, double radius, double density, ElementType type) {
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument("particle radius must be positive and finite");
  }
  if (!(density > 0.0) || !std::isfinite(density)) {
    throw std::invalid_argument("grain density must be positive and finite");
  }
  const double m = density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  state.x.push_back(x);
  state.radius.push_back(radius);
  state.mass.push_back(m);
  state.inertia.push_back(0.4 * m * radius * radius);
  state.type.push_back(type);
  state.v.push_back(Vec3::Zero());
  state.w.push_back(Vec3::Zero());
  state.force.push_back(Vec3::Zero());
  state.torque.push_back(Vec3::Zero());
  state.travel.push_back(Vec3::Zero());
}

void prepareState(State& state, std::size_t n_walls) {
  const std::size_t n = state.size();
  state.contacts = ContactList{};
  state.wall_spring.assign(n_walls * n, Vec3::Zero());
}

std::vector<double> logNormalRadii(const RadiusDistribution& dist, std::size_t n, Rng& rng) {
  if (!(dist.mean > 0.0)) throw std::invalid_argument("mean radius must be positive");
  if (dist.sd < 0.0) throw std::invalid_argument("radius deviation must not be negative");
  const double r_max = dist.r_max > 0.0 ? dist.r_max : std::numeric_limits<double>::infinity();
  if (r_max <= dist.r_min) throw std::invalid_argument("radius cut-offs leave no range");
  const double s2 = std::log1p((dist.sd / dist.mean) * (dist.sd / dist.mean));
  const double s = std::sqrt(s2);
  const double mu = std::log(dist.mean) - 0.5 * s2;
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int tries = 0;; ++tries) {
      const double ri = std::exp(mu + s * standardNormal(rng));
      if (ri >= dist.r_min && ri <= r_max) {
        r[i] = ri;
        break;
      }
      if (tries > 10000) throw std::invalid_argument("radius cut-offs reject every draw");
    }
  }
  return r;
}

void addPacking(State& state, const Packing& packing) {
  if (packing.x.size() != packing.radius.size() || packing.x.size() != packing.density.size()) {
    throw std::invalid_argument("packing arrays differ in length");
  }
  for (std::size_t i = 0; i < packing.x.size(); ++i) {
    addParticle(state, packing.x[i], packing.radius[i], packing.density[i]);
  }
}

namespace {
std::uint64_t spreadBits(std::uint64_t v) {  // 21 bits -> every third bit of 63
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

template <class T>
void permute(std::vector<T>& a, const std::vector<std::size_t>& order) {
  std::vector<T> b(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) b[k] = a[order[k]];
  a.swap(b);
}
}  // namespace

namespace {

// The Morton key of each particle's cell in a grid of the given spacing from lo.
std::vector<std::uint64_t> mortonKeys(const State& state, const Vec3& lo, double spacing) {
  std::vector<std::uint64_t> key(state.size());
  for (std::size_t i = 0; i < state.size(); ++i) {
    std::uint64_t c[3];
    for (int a = 0; a < 3; ++a) {
      const double q = std::floor((state.x[i][a] - lo[a]) / spacing);
      c[a] = static_cast<std::uint64_t>(std::clamp(q, 0.0, 2097151.0));
    }
    key[i] = spreadBits(c[0]) | spreadBits(c[1]) << 1 | spreadBits(c[2]) << 2;
  }
  return key;
}

// Renumbers the particles in ascending key (ties keep their order).
template <class Key>
void applyOrder(State& state, const std::vector<Key>& key) {
  const std::size_t n = state.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  permute(state.x, order);
  permute(state.v, order);
  permute(state.w, order);
  permute(state.radius, order);
  permute(state.mass, order);
  permute(state.inertia, order);
  permute(state.type, order);
  permute(state.force, order);
  permute(state.torque, order);
  permute(state.travel, order);
  state.contacts = ContactList{};
  const std::size_t n_walls = n > 0 ? state.wall_spring.size() / n : 0;
  state.wall_spring.assign(n_walls * n, Vec3::Zero());
}

}  // namespace

void sortSpatially(State& state, const Vec3& lo, double spacing) {
  applyOrder(state, mortonKeys(state, lo, spacing));
}

void sortIntoSlabs(State& state, const Domain& domain, double spacing, int slabs) {
  const std::size_t n = state.size();
  const std::vector<std::uint64_t> morton = mortonKeys(state, domain.lo, spacing);
  std::vector<std::pair<std::size_t, std::uint64_t>> key(n);  // (slab, Morton key)
  for (std::size_t i = 0; i < n; ++i) key[i] = {0, morton[i]};
  if (slabs > 1 && n > 0) {
    // The slab axis: the one where halving the particles (two threads' shares) cuts the least
    // area, the particles' extent across it (the period on a periodic axis, which is cut at its
    // seam as well).
    Vec3 x_min = state.x[0], x_max = state.x[0];
    for (const Vec3& x : state.x) x_min = x_min.cwiseMin(x), x_max = x_max.cwiseMax(x);
    Vec3 extent = x_max - x_min;
    for (int a = 0; a < 3; ++a) {
      if (domain.periodic[a]) extent[a] = domain.hi[a] - domain.lo[a];
    }
    int axis = 0;
    double least = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
      const int cuts = domain.periodic[a] ? 2 : 1;
      const double area = cuts * extent[(a + 1) % 3] * extent[(a + 2) % 3];
      if (area < least) least = area, axis = a;
    }
    // Slab s: the particles of rank [s n / slabs, (s + 1) n / slabs) along the axis (rounded
    // down, as the loops' shares are: blockBegin).
    std::vector<std::size_t> by_axis(n);
    std::iota(by_axis.begin(), by_axis.end(), 0);
    std::stable_sort(by_axis.begin(), by_axis.end(), [&](std::size_t a, std::size_t b) {
      return state.x[a][axis] < state.x[b][axis];
    });
    const std::size_t k = static_cast<std::size_t>(slabs);
    for (std::size_t s = 0; s < k; ++s) {
      for (std::size_t r = n * s / k; r < n * (s + 1) / k; ++r) key[by_axis[r]].first = s;
    }
  }
  applyOrder(state, key);
}

}  // namespace qs::core
