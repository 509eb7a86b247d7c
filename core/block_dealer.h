// Blocks of a loop dealt to the threads of a parallel region ("static with stealing"): each
// thread runs the blocks of its own share in order, then takes from the end of the other shares
// the blocks their owners have not reached. Every block runs once, on one thread. Without
// delays each thread keeps its own share (and its cache); a thread held up (a core the machine
// gives to something else for a while, or a share with more work) is relieved by the others.
// Use for loops whose blocks write disjoint data, so which thread runs a block changes nothing.
//
// A block is claimed by writing the dealing's number into its flag (an atomic exchange: the
// thread that finds an older number has it), so starting a dealing writes nothing but that
// number. Each share's flags lie in cache lines of their own, so owners claiming their own
// blocks never pass a line between cores; only a thief's claims (at the end of a dealing) do.
// Keep one dealer per loop in the Workspace: a copy is a fresh dealer.
#pragma once

#include <omp.h>

#include <array>
#include <atomic>
#include <cstdint>

namespace qs::core {

class BlockDealer {
 public:
  static constexpr int kMaxBlocks = 256;

  BlockDealer() = default;
  BlockDealer(const BlockDealer&) : BlockDealer() {}
  BlockDealer& operator=(const BlockDealer&) { return *this; }

  // Before the parallel region: n_blocks in [1, kMaxBlocks].
  void reset(int n_blocks) {
    n_blocks_ = n_blocks;
    if (++dealing_ == 0) {  // wrapped: no flag may hold a number the count reaches again
      for (auto& f : flag_) f.store(0, std::memory_order_relaxed);
      dealing_ = 1;
    }
  }

  // Inside the region, by every thread: f(block) for each block it wins.
  template <class F>
  void run(F&& f) {
    const int tid = omp_get_thread_num(), nth = omp_get_num_threads();
    const auto share = [&](int t) {
      return static_cast<int>(static_cast<long long>(n_blocks_) * t / nth);
    };
    // Share t's flags start kLine * t slots on: a line's worth of slots lies between shares.
    const int pad = nth <= kMaxShares ? kLine : 0;
    for (int b = share(tid); b < share(tid + 1); ++b) {
      if (!claim(b + pad * tid)) break;  // a thief has taken the rest of this share
      f(b);
    }
    for (int k = 1; k < nth; ++k) {
      const int t = (tid + k) % nth;
      for (int b = share(t + 1) - 1; b >= share(t); --b) {
        if (!claim(b + pad * t)) break;  // its owner (or another thief) has come this far
        f(b);
      }
    }
  }

 private:
  static constexpr int kLine = 64 / sizeof(std::uint32_t);  // flags per cache line
  static constexpr int kMaxShares = 64;  // beyond, the shares' flags are not kept apart

  bool claim(int slot) {
    return flag_[slot].exchange(dealing_, std::memory_order_relaxed) != dealing_;
  }

  int n_blocks_ = 0;
  std::uint32_t dealing_ = 0;
  alignas(64) std::array<std::atomic<std::uint32_t>, kMaxBlocks + kLine * kMaxShares> flag_{};
};

}  // namespace qs::core
