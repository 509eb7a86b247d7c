// Reproducible random numbers. std::mt19937_64 is specified bit for bit by the standard; the
// standard *distributions* are not, so the transforms to uniform and normal variates are ours.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace qs::core {

using Rng = std::mt19937_64;

// Uniform in [0, 1) with 53 random bits.
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Uniform in [lo, hi).
inline double uniform(Rng& rng, double lo, double hi) { return lo + (hi - lo) * uniform01(rng); }

// Standard normal by the Box-Muller transform (one variate per call; the partner is discarded so
// that the generator state is the only state).
inline double standardNormal(Rng& rng) {
  double u1 = uniform01(rng);
  while (u1 <= 0.0) u1 = uniform01(rng);
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace qs::core
