// Thread count for the engine's OpenMP loops. Every parallel loop writes disjoint slots and sums
// per particle in a fixed order, so results do not depend on the count.
#pragma once

#include <omp.h>

#include <array>
#include <atomic>
#include <cstdint>

#include "core/model.h"

namespace qs::core {

inline int threadCount(const Model& model) {
  return model.n_threads > 0 ? model.n_threads : omp_get_max_threads();
}

// Blocks of a loop dealt to the threads of a parallel region ("static with stealing"): each
// thread runs the blocks of its own share in order, then takes from the end of the other shares
// the blocks their owners have not reached. Every block runs once, on one thread. Without
// delays each thread keeps its own share (and its cache); a thread held up (a core the machine
// gives to something else for a while, or a share with more work) is relieved by the others.
// Use for loops whose blocks write disjoint data, so which thread runs a block changes nothing.
class BlockDealer {
 public:
  static constexpr int kMaxBlocks = 256;

  // Before the parallel region: n_blocks in [1, kMaxBlocks].
  void reset(int n_blocks) {
    n_blocks_ = n_blocks;
    for (int b = 0; b < n_blocks; ++b) claimed_[b].store(0, std::memory_order_relaxed);
  }

  // Inside the region, by every thread: f(block) for each block it wins.
  template <class F>
  void run(F&& f) {
    const int tid = omp_get_thread_num(), nth = omp_get_num_threads();
    const auto share = [&](int t) {
      return static_cast<int>(static_cast<long long>(n_blocks_) * t / nth);
    };
    for (int b = share(tid); b < share(tid + 1); ++b) {
      if (!claim(b)) break;  // a thief has taken the rest of this share
      f(b);
    }
    for (int k = 1; k < nth; ++k) {
      const int t = (tid + k) % nth;
      for (int b = share(t + 1) - 1; b >= share(t); --b) {
        if (!claim(b)) break;  // its owner (or another thief) has come this far
        f(b);
      }
    }
  }

 private:
  bool claim(int b) { return claimed_[b].exchange(1, std::memory_order_relaxed) == 0; }

  int n_blocks_ = 0;
  std::array<std::atomic<std::uint8_t>, kMaxBlocks> claimed_{};
};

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
