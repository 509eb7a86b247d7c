// The statistics of an ensemble of realisations: single DEM runs are chaotic (a part in 10^4 of
// one parameter moves the cycles to liquefaction by a third), so a result is a mean with its
// spread and confidence interval over specimen seeds, never one run.
#pragma once

#include <vector>

namespace qs::app {

struct Statistics {
  int n = 0;            // finite values
  int missing = 0;      // NaN values (e.g. realisations that never liquefied)
  double mean = 0.0;
  double sd = 0.0;      // sample standard deviation (n - 1), 0 for one value
  double ci95 = 0.0;    // half-width of the 95 % confidence interval of the mean: t sd / sqrt(n)
  double min = 0.0;
  double max = 0.0;
};

// Over the finite values; NaN mean, sd and interval when there are none.
Statistics statistics(const std::vector<double>& values);

// Student's t quantile t_{0.975, dof}, the two-sided 95 % factor, dof >= 1.
double studentT975(int dof);

}  // namespace qs::app
