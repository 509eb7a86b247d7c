// Thread count for the engine's OpenMP loops. Every parallel loop writes disjoint slots and sums
// per particle in a fixed order, so results do not depend on the count.
#pragma once

#include <omp.h>

#include <cstddef>

#include "core/block_dealer.h"
#include "core/model.h"

namespace qs::core {

inline int threadCount(const Model& model) {
  return model.n_threads > 0 ? model.n_threads : omp_get_max_threads();
}

// Blocks of about 128 particles, a multiple of 8 and at most BlockDealer::kMaxBlocks: block b is
// [b n / blocks, (b + 1) n / blocks). With 2, 4 or 8 threads the shares then end where
// schedule(static) ends them, so each thread keeps the same particles in every stage.
inline int particleBlocks(std::size_t n) {
  const std::size_t b = (n / 128 + 7) / 8 * 8;
  return static_cast<int>(b < 8 ? 8 : (b > BlockDealer::kMaxBlocks ? BlockDealer::kMaxBlocks : b));
}
inline std::size_t blockBegin(std::size_t n, int blocks, int b) {
  return n * static_cast<std::size_t>(b) / static_cast<std::size_t>(blocks);
}

}  // namespace qs::core
