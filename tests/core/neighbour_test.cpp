// Neighbour search: the Verlet list with its half-skin rebuild rule never misses a contact, and
// which superset of candidate pairs the list holds never changes a result (state.h).
#include "core/neighbour.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>

#include "core/measure.h"
#include "core/near_tuner.h"
#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

TEST(Neighbours, VerletListGivesTheSameBitsAsRebuildingEveryStep) {
  // The same pour twice: once with the half-skin rule, once with the list rebuilt before every
  // step. A pair missed by a stale list, or a spring lost across a rebuild, changes the bits.
  test::Scene lazy = test::pour(10, 6, 6, 99, 1);
  test::Scene eager = lazy;
  constexpr int kSteps = 600;
  for (int k = 0; k < kSteps; ++k) {
    step(lazy.model, lazy.state, lazy.ws);
    eager.state.contacts.x_ref.clear();
    step(eager.model, eager.state, eager.ws);
  }
  EXPECT_LT(lazy.ws.n_rebuilds, eager.ws.n_rebuilds / 4) << "the skin should save rebuilds";
  EXPECT_GT(lazy.ws.n_rebuilds, 1) << "the pour should move far enough to need rebuilds";
  EXPECT_GT(touchingPairs(lazy.ws), 0u);
  EXPECT_EQ(stateHash(lazy.state), stateHash(eager.state));
  EXPECT_EQ(lazy.state.x, eager.state.x);
}

TEST(Neighbours, RebuildAfterHalfTheSkin) {
  test::Scene s;
  s.model.domain.hi = Vec3::Constant(0.02);
  s.model.gravity = Vec3::Zero();
  s.model.n_threads = 1;
  addParticle(s.state, Vec3(0.01, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
  addParticle(s.state, Vec3(0.005, 0.005, 0.005), 1.0e-3, test::kQuartzDensity);
  prepareState(s.state, 0);
  EXPECT_TRUE(needsRebuild(s.model, s.state)) << "a fresh state has no list";
  rebuildNeighbours(s.model, s.state, s.ws);
  EXPECT_FALSE(needsRebuild(s.model, s.state));
  s.state.x[1].x() += 0.49 * s.model.skin;
  EXPECT_FALSE(needsRebuild(s.model, s.state));
  s.state.x[1].x() += 0.02 * s.model.skin;
  EXPECT_TRUE(needsRebuild(s.model, s.state));
}

// The near list (workspace.h) is a pure saving: the pair pass visiting only the pairs near
// touching gives the bits of it visiting every candidate, while the pour moves far enough that
// the near gap is left and the list filtered again many times, on one thread and on two.
void expectNearListKeepsTheBits(int n_threads) {
  test::Scene near = test::pour(10, 6, 6, 17, n_threads);
  test::Scene every = near;
  near.ws.near_list = Workspace::NearList::kAlways;
  every.ws.near_list = Workspace::NearList::kNever;
  for (int k = 0; k < 600; ++k) {
    step(near.model, near.state, near.ws);
    step(every.model, every.state, every.ws);
  }
  EXPECT_EQ(every.ws.n_near_passes, 0);
  EXPECT_GT(near.ws.n_near_passes, 300) << "most passes should use the near list";
  EXPECT_GT(near.ws.n_near_filters, 10) << "the pour should leave the near gap again and again";
  EXPECT_GT(near.ws.n_rebuilds, 1);
  EXPECT_EQ(near.ws.n_rebuilds, every.ws.n_rebuilds);
  EXPECT_GT(touchingPairs(near.ws), 0u);
  EXPECT_EQ(stateHash(near.state), stateHash(every.state));
  EXPECT_EQ(near.state.x, every.state.x);
}

TEST(Neighbours, NearListGivesTheBitsOfVisitingEveryCandidate) {
  expectNearListKeepsTheBits(1);
  expectNearListKeepsTheBits(2);
}

TEST(Neighbours, NearListSeesAParticleMovedBetweenSteps) {
  // Two spheres at rest 0.1 mm apart: candidates (skin 0.4 mm), but outside the near gap (at
  // most skin / 8 = 0.05 mm). Moved 0.12 mm into contact between steps, not by the drift (and
  // less than half the skin: no rebuild), the pair must be found all the same.
  const auto scene = [] {
    test::Scene s;
    s.model.domain.hi = Vec3::Constant(0.02);
    s.model.gravity = Vec3::Zero();
    s.model.n_threads = 1;
    s.model.contact = test::directLaw(1.0e4, 2.0e3);
    addParticle(s.state, Vec3(0.01, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
    addParticle(s.state, Vec3(0.0121, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
    test::finish(s);
    return s;
  };
  test::Scene near = scene();
  test::Scene every = scene();
  near.ws.near_list = Workspace::NearList::kAlways;
  every.ws.near_list = Workspace::NearList::kNever;
  for (test::Scene* s : {&near, &every}) {
    for (int k = 0; k < 3; ++k) step(s->model, s->state, s->ws);
    EXPECT_EQ(s->state.force[0], Vec3::Zero());
  }
  ASSERT_GT(near.ws.n_near_passes, 0);
  ASSERT_EQ(near.ws.near_count[0], 0u) << "the pair should lie outside the near list";
  for (test::Scene* s : {&near, &every}) {
    s->state.x[1].x() -= 0.12e-3;
    step(s->model, s->state, s->ws);
  }
  EXPECT_EQ(near.ws.n_rebuilds, every.ws.n_rebuilds);
  EXPECT_LT(near.state.force[0].x(), 0.0) << "the overlap should push sphere 0 away";
  EXPECT_EQ(near.state.force, every.state.force);
  EXPECT_EQ(near.state.x, every.state.x);
}

// The tuner keeps the near list where steps with it took less time, drops it where they took
// more, and compares again after its long stretch. (Fed times, not timed: tests never time.)
TEST(Neighbours, NearListTunerKeepsTheCheaperWay) {
  const auto run = [](NearListTuner& tuner, int steps, double with, double without) {
    int on = 0;
    for (int k = 0; k < steps; ++k) {
      const bool used = tuner.wanted();
      on += used ? 1 : 0;
      tuner.record(used, used ? with : without);
    }
    return on;
  };
  NearListTuner tuner;
  EXPECT_EQ(run(tuner, 128, 0.9, 1.0), 64) << "the trial tries each way half the time";
  EXPECT_TRUE(tuner.keepsNearList());
  EXPECT_EQ(run(tuner, 4096, 0.9, 1.0), 4096);
  // The next trial finds the near list dearer (a bed that now waits on memory): dropped.
  EXPECT_EQ(run(tuner, 128, 1.1, 1.0), 64);
  EXPECT_FALSE(tuner.keepsNearList());
  EXPECT_EQ(run(tuner, 4096, 1.1, 1.0), 0);
  // Saving less than 2 % is not worth the extra arrays.
  EXPECT_EQ(run(tuner, 128, 0.99, 1.0), 64);
  EXPECT_FALSE(tuner.keepsNearList());
  run(tuner, 4096, 0.99, 1.0);
  run(tuner, 128, 0.97, 1.0);
  EXPECT_TRUE(tuner.keepsNearList());
}

TEST(Neighbours, RefusesAPeriodicAxisShorterThanTwoCutOffs) {
  test::Scene s;
  s.model.domain.hi = Vec3(4.0e-3, 0.02, 0.02);  // cut-off 2.4 mm: needs 4.8 mm
  s.model.domain.periodic = {true, false, false};
  addParticle(s.state, Vec3(0.002, 0.01, 0.01), 1.0e-3, test::kQuartzDensity);
  prepareState(s.state, 0);
  EXPECT_THROW(rebuildNeighbours(s.model, s.state, s.ws), std::invalid_argument);
}

}  // namespace
}  // namespace qs::core
