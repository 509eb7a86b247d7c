// A sphere's split mask (bit a set: a cell face of axis a cuts it, so 0 to 7) as a constant:
// the code that depends on it (which pieces and cut faces a sphere has, how it is split) is
// instantiated once per mask, with no branch on the mask inside, and the switch over the eight
// is written only here.
#pragma once

#include <type_traits>

namespace qs::core {

template <int kMask>
using SplitMask = std::integral_constant<int, kMask>;

// f(SplitMask<mask>{}) for mask in 0 .. 7 (anything else as 7). In the hot loops f is a lambda
// marked always_inline: GCC does not inline a generic lambda's call through the switch of its
// own accord, and a call there keeps the loop's sums in memory.
template <class F>
[[gnu::always_inline]] inline decltype(auto) withSplitMask(int mask, F&& f) {
  switch (mask) {
    case 0: return f(SplitMask<0>{});
    case 1: return f(SplitMask<1>{});
    case 2: return f(SplitMask<2>{});
    case 3: return f(SplitMask<3>{});
    case 4: return f(SplitMask<4>{});
    case 5: return f(SplitMask<5>{});
    case 6: return f(SplitMask<6>{});
    default: return f(SplitMask<7>{});
  }
}

}  // namespace qs::core
