// A batch of sphere splits with one split mask, run in SIMD lanes (one sphere a lane). Each lane
// does the operations of sphereSplitPieces (sphere_box.h) in the same order, so the results are
// the same bits; the batch only lets the arctangents and roots of several spheres share
// instructions. The pore-volume stage groups its spheres by mask for this (pore_volume.cpp).
#pragma once

#include <array>

namespace qs::core {

struct SplitBatch {
  static constexpr int kCapacity = 32;
  template <class T>
  using Lane = std::array<T, kCapacity>;
  // In: radius and plane offsets p[a] = plane - centre (m), as sphereSplitPieces takes them.
  alignas(64) Lane<double> r, px, py, pz;
  // Out: volume[m][k] and area[a][j][k] of lane k, indexed as sphereSplitPieces's volume[m] and
  // area[a][j] (m^3, m^2; zero where that split has no piece).
  alignas(64) std::array<Lane<double>, 8> volume;
  alignas(64) std::array<std::array<Lane<double>, 4>, 3> area;
};

// Splits lanes 0 .. count - 1 (count <= kCapacity), every one with split axes `mask` (bit a).
void sphereSplitLanes(int mask, int count, SplitBatch& b);

}  // namespace qs::core
