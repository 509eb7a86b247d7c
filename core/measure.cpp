#include "core/measure.h"

#include <cstring>
#include <numbers>

namespace qs::core {

double kineticEnergy(const State& state) {
  double e = 0.0;
  for (std::size_t i = 0; i < state.size(); ++i) {
    e += 0.5 * state.mass[i] * state.v[i].squaredNorm() +
         0.5 * state.inertia[i] * state.w[i].squaredNorm();
  }
  return e;
}

Vec3 linearMomentum(const State& state) {
  Vec3 p = Vec3::Zero();
  for (std::size_t i = 0; i < state.size(); ++i) p += state.mass[i] * state.v[i];
  return p;
}

Vec3 angularMomentum(const State& state) {
  Vec3 l = Vec3::Zero();
  for (std::size_t i = 0; i < state.size(); ++i) {
    l += state.mass[i] * state.x[i].cross(state.v[i]) + state.inertia[i] * state.w[i];
  }
  return l;
}

std::size_t touchingPairs(const Workspace& ws) {
  std::size_t k = 0;
  for (std::uint8_t t : ws.pair_touching) k += t;
  return k;
}

double coordinationNumber(const State& state, const Workspace& ws) {
  return state.size() ? 2.0 * static_cast<double>(touchingPairs(ws)) / state.size() : 0.0;
}

double solidVolume(const State& state) {
  double v = 0.0;
  for (double r : state.radius) v += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return v;
}

std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h) {
  const auto* c = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) {
    h ^= c[k];
    h *= 1099511628211ULL;
  }
  return h;
}

namespace {
struct Fnv {
  std::uint64_t h = kFnvOffset;
  void bytes(const void* p, std::size_t n) { h = fnv1a(p, n, h); }
  template <class T>
  void vec(const std::vector<T>& v) {
    bytes(v.data(), v.size() * sizeof(T));
  }
};
}  // namespace

std::uint64_t stateHash(const State& state) {
  Fnv f;
  f.bytes(&state.time, sizeof state.time);
  f.bytes(&state.step, sizeof state.step);
  f.vec(state.x);
  f.vec(state.v);
  f.vec(state.w);
  f.vec(state.force);
  f.vec(state.torque);
  f.vec(state.travel);
  f.vec(state.wall_spring);
  // Springs of touching pairs only, keyed by pair, so the hash does not depend on which
  // superset of candidate pairs the list holds.
  const ContactList& cl = state.contacts;
  for (std::size_t i = 0; i + 1 < cl.offset.size(); ++i) {
    for (std::uint32_t p = cl.offset[i]; p < cl.offset[i + 1]; ++p) {
      if (cl.spring[p].squaredNorm() == 0.0) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(i) << 32) | cl.partner[p];
      f.bytes(&key, sizeof key);
      f.bytes(cl.spring[p].data(), sizeof(double) * 3);
    }
  }
  return f.h;
}

}  // namespace qs::core
