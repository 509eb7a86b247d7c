// checkTimeStep: a requested step above the stable limit is refused with both numbers.
#include "core/time_step.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/contact_law.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

// How checkTimeStep prints a step (time_step.cpp), so the test can find both numbers.
std::string printed(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", seconds);
  return buf;
}

struct Packed {
  Model model;
  State state;
};

Packed somePacking() {
  Packed p;
  Rng rng(3);
  for (int i = 0; i < 20; ++i) {
    addParticle(p.state, Vec3(0.003 * i, 0.0, 0.0), uniform(rng, 0.5e-3, 1.5e-3),
                test::kQuartzDensity);
  }
  prepareState(p.state, 0);
  return p;
}

TEST(CheckTimeStep, AcceptsStepsUpToTheLimit) {
  Packed p = somePacking();
  const double limit = stableTimeStep(p.model.contact, p.state.radius, p.state.mass);
  for (double f : {0.01, 0.5, 0.999, 1.0}) {
    p.model.dt = f * limit;
    EXPECT_NO_THROW(checkTimeStep(p.model, p.state)) << "dt = " << f << " x limit";
  }
}

TEST(CheckTimeStep, RefusesAStepAboveTheLimitWithBothNumbers) {
  Packed p = somePacking();
  const double limit = stableTimeStep(p.model.contact, p.state.radius, p.state.mass);
  p.model.dt = 1.01 * limit;
  try {
    checkTimeStep(p.model, p.state);
    FAIL() << "a step 1 % above the limit was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(printed(p.model.dt)), std::string::npos) << msg;
    EXPECT_NE(msg.find(printed(limit)), std::string::npos) << msg;
  }
  // Just above: the next representable double.
  p.model.dt = std::nextafter(limit, 1.0);
  EXPECT_THROW(checkTimeStep(p.model, p.state), std::invalid_argument);
}

TEST(CheckTimeStep, RefusesNonPositiveOrNonFiniteSteps) {
  Packed p = somePacking();
  for (double dt : {0.0, -1.0e-6, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    p.model.dt = dt;
    EXPECT_THROW(checkTimeStep(p.model, p.state), std::invalid_argument) << "dt = " << dt;
  }
}

TEST(CheckTimeStep, TheLimitFollowsTheStiffness) {
  // Four times stiffer springs halve the limit: a step fine for the soft law is refused.
  Packed p = somePacking();
  p.model.contact = test::directLaw(1.0e4, 2.0e3);
  const double limit = stableTimeStep(p.model.contact, p.state.radius, p.state.mass);
  p.model.dt = 0.9 * limit;
  EXPECT_NO_THROW(checkTimeStep(p.model, p.state));
  p.model.contact = test::directLaw(4.0e4, 8.0e3);
  EXPECT_NEAR(stableTimeStep(p.model.contact, p.state.radius, p.state.mass) / limit, 0.5, 1e-12);
  EXPECT_THROW(checkTimeStep(p.model, p.state), std::invalid_argument);
}

}  // namespace
}  // namespace qs::core
