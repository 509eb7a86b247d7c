// What a run reports when it ends: the few numbers its procedure is run for (cycles to
// liquefaction, the boiling onset's gradient, the consolidation's modulus and degree of
// consolidation, ...), each with its unit and meaning. Computed from the history and the
// controller; the runner prints them and writes them to summary.csv, and an ensemble of
// realisations gives their statistics.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "app/sim/simulation.h"

namespace qs::app {

struct Metric {
  std::string name;     // short, a CSV column: "N_L", "onset_ratio"
  std::string unit;     // "-", "Pa", "m"
  double value = 0.0;   // NaN: not reached in this run (e.g. never liquefied)
  std::string meaning;  // one line
};

std::vector<Metric> runMetrics(const Simulation& sim);

// A wall-clock span for people: "42 s", "3 min 05 s", "1 h 12 min"; "?" when not finite or < 0.
std::string formatDuration(double seconds);

// The least-squares line y = intercept + slope x through the points (about their means); NaN
// for fewer than two points or no spread in x.
struct LineFit {
  double slope = std::numeric_limits<double>::quiet_NaN();
  double intercept = std::numeric_limits<double>::quiet_NaN();
};
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y);

// Terzaghi's average degree of one-dimensional consolidation under a uniform initial excess
// pressure, one drained face: U(T) = 1 - sum_m 2/M^2 exp(-M^2 T), M = pi (2m + 1)/2, -.
double terzaghiU(double time_factor);

// Seed, Martin and Lysmer (1975): r_u = 1/2 + arcsin(2 (N/N_L)^(1/alpha) - 1) / pi for
// N <= N_L (1 beyond), -.
double seedRu(double cycle_ratio, double alpha);

}  // namespace qs::app
