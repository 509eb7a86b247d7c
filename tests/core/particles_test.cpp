// Particle creation: log-normal radii with the requested moments and cut-offs, reproducible
// generation, mass and inertia from the grain density, imported packings, spatial sorting.
#include "core/particles.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

// The acceptance band for the sample moments over 1e4 draws. Statistically: for the
// coefficient of variation 0.3 used here the standard error of the sample mean is 0.3 % and that
// of the sample deviation ~1 % (log-normal kurtosis 4.6), so 3 % is three standard errors of
// the deviation; the seed is fixed, so the test is deterministic.
constexpr double kMomentTol = 0.03;
constexpr std::size_t kDraws = 10'000;
// mass and inertia are one formula away from the radius: a few roundings.
constexpr double kFormulaRelTol = 1.0e-14;

struct Moments {
  double mean, sd;
};

Moments moments(const std::vector<double>& r) {
  double sum = 0.0;
  for (double x : r) sum += x;
  const double mean = sum / r.size();
  double ss = 0.0;
  for (double x : r) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / (r.size() - 1))};
}

TEST(LogNormalRadii, HaveTheRequestedMeanAndDeviation) {
  for (const auto& [mean, sd] : {std::pair{1.0e-3, 0.3e-3}, std::pair{0.2e-3, 0.05e-3}}) {
    Rng rng(42);
    RadiusDistribution dist;
    dist.mean = mean;
    dist.sd = sd;
    const std::vector<double> r = logNormalRadii(dist, kDraws, rng);
    ASSERT_EQ(r.size(), kDraws);
    const Moments m = moments(r);
    EXPECT_NEAR(m.mean / mean, 1.0, kMomentTol) << "mean " << m.mean;
    EXPECT_NEAR(m.sd / sd, 1.0, kMomentTol) << "sd " << m.sd;
    // Log-normal, not normal: ln r has mean ln(mean) - s^2/2 and deviation s.
    const double s2 = std::log1p(sd * sd / (mean * mean));
    std::vector<double> logs(r.size());
    std::transform(r.begin(), r.end(), logs.begin(), [](double x) { return std::log(x); });
    const Moments ml = moments(logs);
    EXPECT_NEAR(ml.mean, std::log(mean) - 0.5 * s2, kMomentTol * std::sqrt(s2));
    EXPECT_NEAR(ml.sd / std::sqrt(s2), 1.0, kMomentTol);
  }
}

TEST(LogNormalRadii, RespectTheCutOffs) {
  Rng rng(7);
  RadiusDistribution dist;
  dist.mean = 1.0e-3;
  dist.sd = 0.3e-3;
  dist.r_min = 0.8e-3;
  dist.r_max = 1.4e-3;
  const std::vector<double> r = logNormalRadii(dist, kDraws, rng);
  const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
  EXPECT_GE(*lo, dist.r_min);
  EXPECT_LE(*hi, dist.r_max);
  // The cut-offs bite (over a third of the untruncated draws lie outside), and the sample comes
  // close to both of them.
  EXPECT_LT(*lo, dist.r_min + 0.01e-3);
  EXPECT_GT(*hi, dist.r_max - 0.01e-3);
}

TEST(LogNormalRadii, ZeroDeviationGivesTheMean) {
  Rng rng(1);
  RadiusDistribution dist;
  dist.mean = 1.5e-3;
  for (double r : logNormalRadii(dist, 100, rng)) EXPECT_NEAR(r, 1.5e-3, 1e-18);
}

TEST(LogNormalRadii, AreReproducibleFromTheSeed) {
  RadiusDistribution dist;
  dist.mean = 1.0e-3;
  dist.sd = 0.2e-3;
  Rng a(123), b(123), c(124);
  const auto ra = logNormalRadii(dist, 1000, a);
  EXPECT_EQ(ra, logNormalRadii(dist, 1000, b));
  EXPECT_NE(ra, logNormalRadii(dist, 1000, c));
}

TEST(LogNormalRadii, RejectBadParameters) {
  Rng rng(1);
  RadiusDistribution dist;
  dist.mean = -1.0;
  EXPECT_THROW(logNormalRadii(dist, 1, rng), std::invalid_argument);
  dist.mean = 1.0e-3;
  dist.r_min = 2.0e-3;
  dist.r_max = 1.0e-3;
  EXPECT_THROW(logNormalRadii(dist, 1, rng), std::invalid_argument);
}

TEST(Particles, MassAndInertiaFromDensity) {
  State state;
  addParticle(state, Vec3::Zero(), 2.0e-3, 2650.0);
  const double m = 2650.0 * 4.0 / 3.0 * std::numbers::pi * 8.0e-9;
  EXPECT_NEAR(state.mass[0] / m, 1.0, kFormulaRelTol);
  EXPECT_NEAR(state.inertia[0] / (0.4 * m * 4.0e-6), 1.0, kFormulaRelTol);
  EXPECT_THROW(addParticle(state, Vec3::Zero(), 0.0, 2650.0), std::invalid_argument);
  EXPECT_THROW(addParticle(state, Vec3::Zero(), 1.0e-3, -1.0), std::invalid_argument);
}

TEST(Particles, PackingIsImportedAsGiven) {
  Packing p;
  p.x = {Vec3(0.0, 0.0, 1.0), Vec3(1.0, 2.0, 3.0)};
  p.radius = {1.0e-3, 2.0e-3};
  p.density = {2650.0, 1000.0};
  State state;
  addPacking(state, p);
  ASSERT_EQ(state.size(), 2u);
  EXPECT_EQ(state.x[1], p.x[1]);
  EXPECT_EQ(state.radius[1], 2.0e-3);
  EXPECT_NEAR(state.mass[1], test::sphereMass(2.0e-3, 1000.0), 1e-14 * state.mass[1]);
  p.density.pop_back();
  EXPECT_THROW(addPacking(state, p), std::invalid_argument);
}

// n spheres placed at random in [0, size), each velocity a tag tying it to its position
// (v = 10 x), so a reordering that moved one array without the others shows.
State taggedSpheres(int n, const Vec3& size, std::uint64_t seed, int n_walls) {
  State state;
  Rng rng(seed);
  for (int i = 0; i < n; ++i) {
    const Vec3 x(uniform(rng, 0, size.x()), uniform(rng, 0, size.y()), uniform(rng, 0, size.z()));
    addParticle(state, x, uniform(rng, 0.5e-3, 1.5e-3), test::kQuartzDensity);
    state.v.back() = 10.0 * x;
  }
  prepareState(state, n_walls);
  return state;
}

TEST(Particles, SortSpatiallyPermutesEveryArrayTogether) {
  State state = taggedSpheres(200, Vec3::Constant(0.05), 5, 1);
  const std::vector<Vec3> x_before = state.x;
  sortSpatially(state, Vec3::Zero(), 2.0e-3);
  ASSERT_EQ(state.size(), 200u);
  for (std::size_t i = 0; i < state.size(); ++i) {
    EXPECT_EQ(state.v[i], 10.0 * state.x[i]);
    EXPECT_NEAR(state.mass[i], test::sphereMass(state.radius[i], test::kQuartzDensity),
                1e-14 * state.mass[i]);
    EXPECT_NE(std::find(x_before.begin(), x_before.end(), state.x[i]), x_before.end());
  }
  EXPECT_EQ(state.wall_spring.size(), 200u);
}

TEST(Particles, SortIntoSlabsCutsTheThinWayAndSortsEachSlabSpatially) {
  // A region 60 x 20 x 40 mm, periodic in x: halving across z cuts 60 x 20 mm^2, across y
  // 60 x 40, across x twice 20 x 40 (the seam too). So the slabs lie along z.
  Domain domain;
  domain.hi = Vec3(0.06, 0.02, 0.04);
  domain.periodic = {true, false, false};
  State state = taggedSpheres(1001, domain.hi, 11, 2);
  const State before = state;
  const int slabs = 4;
  sortIntoSlabs(state, domain, 2.0e-3, slabs);
  const std::size_t n = state.size();
  ASSERT_EQ(n, 1001u);
  EXPECT_EQ(state.wall_spring.size(), 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(state.v[i], 10.0 * state.x[i]);
    EXPECT_NEAR(state.mass[i], test::sphereMass(state.radius[i], test::kQuartzDensity),
                1e-14 * state.mass[i]);
  }
  for (int s = 0; s < slabs; ++s) {
    const std::size_t begin = n * s / slabs, end = n * (s + 1) / slabs;
    // Each slab is a whole layer: below every particle of the next.
    if (s + 1 < slabs) {
      double top = -1.0, next_bottom = 1.0;
      for (std::size_t i = begin; i < end; ++i) top = std::max(top, state.x[i].z());
      for (std::size_t i = end; i < n * (s + 2) / slabs; ++i) {
        next_bottom = std::min(next_bottom, state.x[i].z());
      }
      EXPECT_LE(top, next_bottom) << "slab " << s;
    }
    // Within it, the order sortSpatially gives its particles (taken in their old order).
    State layer;
    for (std::size_t i = 0; i < n; ++i) {
      const auto in = std::find(state.x.begin() + begin, state.x.begin() + end, before.x[i]);
      if (in != state.x.begin() + end) {
        addParticle(layer, before.x[i], before.radius[i], test::kQuartzDensity);
      }
    }
    prepareState(layer, 2);
    sortSpatially(layer, domain.lo, 2.0e-3);
    ASSERT_EQ(layer.size(), end - begin);
    for (std::size_t k = 0; k < layer.size(); ++k) EXPECT_EQ(layer.x[k], state.x[begin + k]);
  }
  // One slab: sortSpatially's order.
  State one = before;
  sortIntoSlabs(one, domain, 2.0e-3, 1);
  State morton = before;
  sortSpatially(morton, domain.lo, 2.0e-3);
  EXPECT_EQ(one.x, morton.x);
}

}  // namespace
}  // namespace qs::core
