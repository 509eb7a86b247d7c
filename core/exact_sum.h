// A sum of doubles that is exact, so the same whatever the order of its terms: the pressure
// solve's dot products add their tiles' partials with it (pore_pressure.cpp), so they do not
// depend on which process or thread computed which tile, nor on the order they are combined in.
//
// A double is m 2^(e - 1075) with an integer m < 2^53 and its exponent field e (1 for the
// subnormals). The sum keeps every term's bits in fixed-point bins of 32 bits each, bin k for
// the bits of weight 2^(32 k - 1074) to 2^(32 k - 1043): a term adds m 2^((e - 1) mod 32), at
// most 85 bits, to three neighbouring bins, each part below 2^32. A bin is a signed 64-bit
// integer, so 2^31 terms (and sums of sums) fit without carrying. Two sums are merged bin by bin,
// as integers, exactly; across processes an MPI sum of the bins does the same (bins()).
//
// value() carries the bins into the canonical form (each bin in [0, 2^32), the sign in the top
// one) and rounds that one number to a double, so equal sums give equal bits. A term that is
// not finite makes the sum NaN.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace qs::core {

class ExactSum {
 public:
  static constexpr int kBins = 67;  // (2046 - 1) / 32 + 3: the largest exponent's three bins

  void add(double x) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int e = static_cast<int>((bits >> 52) & 0x7ff);
    if (e == 0x7ff) {
      bin_[kBins - 1] = kNotFinite;
      return;
    }
    std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
    if (m == 0 && e == 0) return;
    int shift = 0;  // position of m's lowest bit above 2^-1074
    if (e != 0) {
      m |= std::uint64_t{1} << 52;
      shift = e - 1;
    }
    const int k = shift >> 5;
    const unsigned __int128 v = static_cast<unsigned __int128>(m) << (shift & 31);
    const auto lo = static_cast<std::int64_t>(static_cast<std::uint64_t>(v) & 0xffffffffu);
    const auto mid = static_cast<std::int64_t>(static_cast<std::uint64_t>(v >> 32) & 0xffffffffu);
    const auto hi = static_cast<std::int64_t>(static_cast<std::uint64_t>(v >> 64));
    if (bits >> 63) {
      bin_[k] -= lo, bin_[k + 1] -= mid, bin_[k + 2] -= hi;
    } else {
      bin_[k] += lo, bin_[k + 1] += mid, bin_[k + 2] += hi;
    }
  }

  void merge(const ExactSum& o) {
    if (o.notFinite()) bin_[kBins - 1] = kNotFinite;
    if (notFinite()) return;
    for (int k = 0; k < kBins; ++k) bin_[k] += o.bin_[k];
  }

  void clear() { bin_.fill(0); }

  // The sum rounded to a double (the same bits for equal sums), NaN if a term was not finite.
  double value() const {
    if (notFinite()) return std::numeric_limits<double>::quiet_NaN();
    // Carry into canonical form: bins 0..kBins-2 in [0, 2^32), the rest (and the sign) on top.
    std::array<std::int64_t, kBins> b = bin_;
    for (int k = 0; k + 1 < kBins; ++k) {
      const std::int64_t carry = b[k] >> 32;  // floor division by 2^32
      b[k] -= carry * (std::int64_t{1} << 32);
      b[k + 1] += carry;
    }
    const bool negative = b[kBins - 1] < 0;
    if (negative) {
      // The magnitude: -b, carried again (two's complement over the bins).
      for (int k = 0; k < kBins; ++k) b[k] = -b[k];
      for (int k = 0; k + 1 < kBins; ++k) {
        const std::int64_t carry = b[k] >> 32;
        b[k] -= carry * (std::int64_t{1} << 32);
        b[k + 1] += carry;
      }
    }
    // The top nonzero bins, which hold every bit a double can keep (more than 53 + 32), added
    // from the lowest so that each addition is exact but the last rounding.
    int top = kBins - 1;
    while (top > 0 && b[top] == 0) --top;
    double s = 0.0;
    for (int k = std::max(0, top - 3); k <= top; ++k) {
      s += std::ldexp(static_cast<double>(b[k]), 32 * k - 1074);
    }
    return negative ? -s : s;
  }

  // The bins, for an MPI sum across processes (MPI_INT64_T, MPI_SUM: exact while the terms of
  // all the sums together are below 2^31).
  std::int64_t* bins() { return bin_.data(); }
  const std::int64_t* bins() const { return bin_.data(); }

 private:
  // The top bin takes no term's bits (a finite term reaches bin kBins - 2 at most), only this
  // mark; a sum of sums with marks stays at or below it (2^23 of them fit).
  static constexpr std::int64_t kNotFinite = -(std::int64_t{1} << 40);
  bool notFinite() const { return bin_[kBins - 1] <= kNotFinite; }

  std::array<std::int64_t, kBins> bin_{};
};

}  // namespace qs::core
