// The calculation region: an axis-aligned box, periodic or bounded per axis, and the
// minimum-image rule for periodic axes.
#pragma once

#include <array>
#include <cmath>

#include "core/vec.h"

namespace qs::core {

struct Domain {
  Vec3 lo = Vec3::Zero();                           // lower corner, m
  Vec3 hi = Vec3::Ones();                           // upper corner, m
  std::array<bool, 3> periodic = {false, false, false};  // per axis x, y, z

  Vec3 length() const { return hi - lo; }
};

// Shortest periodic image of a separation d (= x_j - x_i) for positions already wrapped into the
// box: on a periodic axis |d| < L, so one conditional shift brings it into [-L/2, L/2].
inline Vec3 minimumImage(const Domain& domain, Vec3 d) {
  for (int a = 0; a < 3; ++a) {
    if (!domain.periodic[a]) continue;
    const double l = domain.hi[a] - domain.lo[a];
    if (d[a] > 0.5 * l) {
      d[a] -= l;
    } else if (d[a] < -0.5 * l) {
      d[a] += l;
    }
  }
  return d;
}

// minimumImage with the box's lengths hoisted out of a hot loop.
struct PeriodicImage {
  bool periodic[3];
  double len[3];
  double half[3];

  explicit PeriodicImage(const Domain& domain) {
    for (int a = 0; a < 3; ++a) {
      periodic[a] = domain.periodic[a];
      len[a] = domain.hi[a] - domain.lo[a];
      half[a] = 0.5 * len[a];
    }
  }

  Vec3 image(Vec3 d) const {
    for (int a = 0; a < 3; ++a) {
      if (periodic[a]) {
        if (d[a] > half[a]) {
          d[a] -= len[a];
        } else if (d[a] < -half[a]) {
          d[a] += len[a];
        }
      }
    }
    return d;
  }
};

// Brings a position back into [lo, hi) on the periodic axes.
inline void wrapPosition(const Domain& domain, Vec3& x) {
  for (int a = 0; a < 3; ++a) {
    if (!domain.periodic[a]) continue;
    const double l = domain.hi[a] - domain.lo[a];
    if (x[a] >= domain.hi[a]) {
      x[a] -= l;
      if (x[a] >= domain.hi[a]) x[a] = domain.lo[a] + std::fmod(x[a] - domain.lo[a], l);
    } else if (x[a] < domain.lo[a]) {
      x[a] += l;
      if (x[a] < domain.lo[a]) x[a] = domain.hi[a] - std::fmod(domain.hi[a] - x[a], l);
      if (x[a] >= domain.hi[a]) x[a] = domain.lo[a];
    }
  }
}

}  // namespace qs::core
