// BlockDealer (block_dealer.h): every block of every dealing runs exactly once, whoever runs it,
// and a thread held up has its last blocks taken by the other.
#include "core/block_dealer.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <atomic>
#include <chrono>
#include <thread>

namespace qs::core {
namespace {

TEST(BlockDealer, EveryBlockRunsOnceAndAHeldUpThreadIsRelieved) {
  constexpr int kBlocks = 40, kDealings = 300;
  BlockDealer dealer;
  int stolen = 0;
  for (int d = 0; d < kDealings; ++d) {
    std::array<std::atomic<int>, kBlocks> runs{};
    std::array<int, kBlocks> by{};
    const int blocks = 8 + d % (kBlocks - 7);  // 8 .. 40, changing from dealing to dealing
    dealer.reset(blocks);
    const int slow = d % 2;  // the thread held up on its first block this dealing
#pragma omp parallel num_threads(2)
    {
      const int tid = omp_get_thread_num();
      bool first = true;
      dealer.run([&](int b) {
        if (tid == slow && first && d % 3 == 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        first = false;
        runs[b].fetch_add(1);
        by[b] = tid;
      });
    }
    for (int b = 0; b < kBlocks; ++b) {
      ASSERT_EQ(runs[b].load(), b < blocks ? 1 : 0) << "dealing " << d << ", block " << b;
    }
    // Blocks of the held-up thread's share run by the other.
    if (omp_get_max_threads() >= 2 && d % 3 == 0) {
      const int lo = slow == 0 ? 0 : blocks / 2, hi = slow == 0 ? blocks / 2 : blocks;
      for (int b = lo; b < hi; ++b) stolen += by[b] != slow;
    }
  }
  // Two milliseconds is hundreds of times a block's work here: the other thread takes over.
  if (omp_get_max_threads() >= 2) {
    EXPECT_GT(stolen, 0);
  }
}

}  // namespace
}  // namespace qs::core
