// The ensemble statistics against hand values and tables: the sample mean and standard
// deviation, Student's t quantiles (the 95 % interval of the mean), NaN realisations counted
// apart.
#include <gtest/gtest.h>

#include <cmath>

#include "app/study/statistics.h"

namespace qs::app {
namespace {

TEST(Statistics, MeanSampleDeviationAndIntervalOfTheMean) {
  // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, sum of squares about it 32, sample sd sqrt(32/7).
  const Statistics s = statistics({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8);
  EXPECT_EQ(s.missing, 0);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(s.ci95, 2.364624 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-4);  // t_{0.975,7}, 4 places
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(Statistics, NotANumberIsMissingNotAValue) {
  const Statistics s = statistics({1.0, NAN, 3.0, NAN});
  EXPECT_EQ(s.n, 2);
  EXPECT_EQ(s.missing, 2);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  const Statistics none = statistics({NAN, NAN});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
  const Statistics one = statistics({4.0});
  EXPECT_EQ(one.sd, 0.0);
}

TEST(Statistics, StudentQuantilesMatchTheTable) {
  // t_{0.975, dof} from the standard tables (e.g. NIST/SEMATECH e-Handbook, table 1.4.2.7).
  const std::pair<int, double> table[] = {{1, 12.706}, {2, 4.303}, {3, 3.182}, {4, 2.776},
                                          {9, 2.262}, {19, 2.093}, {29, 2.045}, {100, 1.984}};
  for (const auto& [dof, t] : table) EXPECT_NEAR(studentT975(dof), t, 2e-3) << dof;
  EXPECT_NEAR(studentT975(100000), 1.960, 2e-3);  // the normal's limit
}

}  // namespace
}  // namespace qs::app
