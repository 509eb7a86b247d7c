// Whole-specimen measures: energies, momenta, coordination, and a hash of the state for the
// determinism tests.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/model.h"
#include "core/state.h"
#include "core/workspace.h"

namespace qs::core {

double kineticEnergy(const State& state);             // translational + rotational, J
Vec3 linearMomentum(const State& state);              // kg m/s
Vec3 angularMomentum(const State& state);             // about the origin, incl. spins, kg m^2/s
std::size_t touchingPairs(const Workspace& ws);       // pairs in contact at the last evaluation
double coordinationNumber(const State& state, const Workspace& ws);  // 2*pairs/particles
double solidVolume(const State& state);               // sum of the spheres' volumes, m^3

// FNV-1a (64 bit) over n bytes, continuing from h: any one flipped bit changes it.
inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ULL;
std::uint64_t fnv1a(const void* data, std::size_t n, std::uint64_t h = kFnvOffset);

// FNV-1a over the bytes of every field of the state that evolves (positions, velocities,
// spins, forces, unwrapped travel, springs, time). Equal hashes mean equal bits.
std::uint64_t stateHash(const State& state);

}  // namespace qs::core
