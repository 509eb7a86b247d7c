// The exact sum the pressure solve's dot products use (core/exact_sum.h): exact, so the same bits
// in any order and any grouping of its terms.
#include "core/exact_sum.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace qs::core {
namespace {

double sumOf(const std::vector<double>& v) {
  ExactSum s;
  for (double x : v) s.add(x);
  return s.value();
}

TEST(ExactSum, KeepsWhatRoundingLoses) {
  // Added in order in doubles these give 0 and 0.9999999999999999; exactly, 1 and 1 (the
  // nearest double to ten times the double nearest 0.1 is 1).
  EXPECT_EQ(sumOf({1e16, 1.0, -1e16}), 1.0);
  EXPECT_EQ(sumOf(std::vector<double>(10, 0.1)), 1.0);
  EXPECT_EQ(sumOf({1e300, 1e-300, -1e300}), 1e-300);
  EXPECT_EQ(sumOf({-2.5, -0.25}), -2.75);
  EXPECT_EQ(sumOf({}), 0.0);
  // The smallest subnormal ten times: exactly ten of it.
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_EQ(sumOf(std::vector<double>(10, tiny)), 10 * tiny);
  // The largest finite value, and its own negative.
  const double big = std::numeric_limits<double>::max();
  EXPECT_EQ(sumOf({big, 0.5, -big}), 0.5);
}

TEST(ExactSum, SameBitsInAnyOrderAndGrouping) {
  // Terms over 600 decades with both signs, and pairs that cancel exactly, so the exact sum is
  // known: the sum of the unpaired terms, which are powers of two far apart (exact in a double).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  std::uniform_int_distribution<int> exponent(-1000, 1000);
  std::vector<double> v;
  for (int i = 0; i < 2000; ++i) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    v.push_back(x);
    v.push_back(-x);
  }
  v.push_back(std::ldexp(1.0, 40));
  v.push_back(std::ldexp(1.0, -20));
  v.push_back(-std::ldexp(1.0, -70));
  const double exact = std::ldexp(1.0, 40) + std::ldexp(1.0, -20) - std::ldexp(1.0, -70);
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(v.begin(), v.end(), rng);
    // Split into a random number of parts, summed apart and merged in a random order.
    const int parts = 1 + trial % 7;
    std::vector<ExactSum> part(parts);
    for (std::size_t i = 0; i < v.size(); ++i) part[rng() % parts].add(v[i]);
    std::shuffle(part.begin(), part.end(), rng);
    ExactSum all;
    for (const ExactSum& p : part) all.merge(p);
    EXPECT_EQ(all.value(), exact) << "trial " << trial;
  }
}

TEST(ExactSum, NotFiniteTermsMakeItNaN) {
  EXPECT_TRUE(std::isnan(sumOf({1.0, std::numeric_limits<double>::infinity()})));
  EXPECT_TRUE(std::isnan(sumOf({std::numeric_limits<double>::quiet_NaN(), 2.0})));
  ExactSum a, b;
  a.add(1.0);
  b.add(std::numeric_limits<double>::quiet_NaN());
  a.merge(b);
  a.add(3.0);
  EXPECT_TRUE(std::isnan(a.value()));
}

}  // namespace
}  // namespace qs::core
