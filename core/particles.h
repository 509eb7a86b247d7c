// Creating particles: log-normal radii, the seed's grid placement, imported packings, and a
// one-off spatial reordering for cache locality.
#pragma once

#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "core/domain.h"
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

// As sortSpatially within each of `slabs` slabs of equal particle count, slab after slab, cut
// across the axis where halving the particles cuts the least area (a periodic axis is cut at its
// seam too).
// With one slab per thread, the particles a thread owns (the loops share them out by index)
// have fewer partners owned by another: fewer cache lines pass between the cores each step.
void sortIntoSlabs(State& state, const Domain& domain, double spacing, int slabs);
// The slabs the programs order by: the shares of 1, 2, 4 or 8 threads are whole slabs, and the
// order (so every bit of a run) does not depend on the thread count.
constexpr int kOrderSlabs = 8;

}  // namespace qs::core
