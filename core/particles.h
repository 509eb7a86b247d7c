// Creating particles: log-normal radii, the seed's grid placement, imported packings, and a
// one-off spatial reordering for cache locality.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "core/state.h"
#include "core/vec.h"

namespace qs::core {

// Log-normal radii with the given arithmetic mean and standard deviation (m). With
// s^2 = ln(1 + sd^2/mean^2) and mu = ln(mean) - s^2/2, r = exp(mu + s*N(0,1)) has exactly that
// mean and deviation. Draws outside [r_min, r_max] are drawn again (a truncated distribution:
// its moments move slightly when the cut-offs bite); r_min = 0 and r_max = inf disable them.
struct RadiusDistribution {
  double mean = 1.0e-3;  // m
  double sd = 0.0;       // m
  double r_min = 0.0;    // m
  double r_max = 0.0;    // m; 0 = no upper cut-off
};
std::vector<double> logNormalRadii(const RadiusDistribution& dist, std::size_t n, Rng& rng);

// A packing made elsewhere: centres (m), radii (m) and grain densities (kg/m^3).
struct Packing {
  std::vector<Vec3> x;
  std::vector<double> radius;
  std::vector<double> density;
};

// Appends every particle of the packing to the state.
void addPacking(State& state, const Packing& packing);

// Reorders particles along a Z-order (Morton) curve of a grid of the given spacing (m), so that
// near particles are near in memory. Only for states with no contact history (before the first
// step): it renumbers particles.
void sortSpatially(State& state, const Vec3& lo, double spacing);

}  // namespace qs::core
