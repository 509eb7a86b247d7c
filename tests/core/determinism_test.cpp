// Determinism (docs/style.md): a golden state hash after 1,000 steps of a 2,000-sphere pour, the same
// for 1 and 2 threads, and N + N steps across a copy of the State (fresh Workspace) equal to 2N
// steps, bit for bit.
//
// The golden constant is for this build (compiler, flags, Eigen): the engine promises the same
// bits for the same build, not across compilers. When a deliberate change to the physics or to
// the order of floating-point operations moves it, the test prints the new value; update
// kGoldenPourHash in the same commit and say why.
#include "core/measure.h"

#include <gtest/gtest.h>

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/step.h"
#include "tests/core/test_scenes.h"

namespace qs::core {
namespace {

constexpr std::uint64_t kGoldenPourHash = 0x93f624373ca38d72ULL;
constexpr std::uint64_t kSeed = 2026;
constexpr std::int64_t kSteps = 1000;

// 20 x 10 x 10 = 2,000 spheres.
test::Scene makePour(int n_threads) { return test::pour(20, 10, 10, kSeed, n_threads); }

std::size_t wallContacts(const State& s) {
  std::size_t k = 0;
  for (const Vec3& xi : s.wall_spring) k += xi.squaredNorm() > 0.0;
  return k;
}

// Particles whose unwrapped travel in x differs from their stored displacement by a box
// length: they crossed the periodic seam.
std::size_t seamCrossings(const State& s, const State& start, double length_x) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    k += std::abs(s.travel[i].x() - (s.x[i].x() - start.x[i].x())) > 0.5 * length_x;
  }
  return k;
}

TEST(Determinism, PourHashIsGoldenAndThreadIndependent) {
  test::Scene one = makePour(1);
  ASSERT_EQ(one.state.size(), 2000u);
  const State start = one.state;
  advance(one.model, one.state, one.ws, kSteps);
  const std::uint64_t h1 = stateHash(one.state);
  const std::size_t crossed = seamCrossings(one.state, start, one.model.domain.length().x());
  std::printf("pour after %lld steps: stateHash = 0x%016" PRIx64 "ULL, %zu touching pairs, "
              "%zu wall contacts with spring, %zu seam crossings\n",
              static_cast<long long>(kSteps), h1, touchingPairs(one.ws), wallContacts(one.state),
              crossed);
  // Not a trivial state: the pour is colliding with itself and the base, and crossing the seam
  // (this build: 44 touching pairs, 4 wall springs, 85 crossings).
  EXPECT_GT(touchingPairs(one.ws), 20u);
  EXPECT_GT(wallContacts(one.state), 0u);
  EXPECT_GT(crossed, 0u);

  test::Scene two = makePour(2);
  advance(two.model, two.state, two.ws, kSteps);
  EXPECT_EQ(stateHash(two.state), h1) << "1 and 2 threads must give the same bits";
  EXPECT_EQ(two.state.x, one.state.x);

  EXPECT_EQ(h1, kGoldenPourHash) << "golden hash changed: now 0x" << std::hex << h1
                                 << " (update kGoldenPourHash only for a deliberate change)";
}

TEST(Determinism, CopiedStateContinuesBitForBit) {
  // One thread here (thread independence is the test above): cheaper on a loaded machine.
  constexpr std::int64_t kHalf = kSteps / 2;
  test::Scene straight = makePour(1);
  advance(straight.model, straight.state, straight.ws, 2 * kHalf);

  test::Scene first = makePour(1);
  advance(first.model, first.state, first.ws, kHalf);
  // "Save and load": a deep copy of the State, continued with a fresh Workspace (neighbour
  // lists rebuilt from scratch at a different step than in the straight run).
  State copy = first.state;
  first.state = State{};
  Workspace fresh;
  advance(first.model, copy, fresh, kHalf);

  EXPECT_EQ(copy.step, straight.state.step);
  EXPECT_EQ(copy.x, straight.state.x);
  EXPECT_EQ(copy.v, straight.state.v);
  EXPECT_EQ(copy.w, straight.state.w);
  EXPECT_EQ(copy.wall_spring, straight.state.wall_spring);
  EXPECT_EQ(stateHash(copy), stateHash(straight.state));
  EXPECT_EQ(copy.rng, straight.state.rng);
}

TEST(Determinism, HashSeesEveryEvolvingField) {
  test::Scene s = test::pour(8, 4, 4, kSeed, 1);
  advance(s.model, s.state, s.ws, 500);
  const std::uint64_t h = stateHash(s.state);
  auto changed = [&](auto&& mutate) {
    State c = s.state;
    mutate(c);
    return stateHash(c) != h;
  };
  EXPECT_TRUE(changed([](State& c) { c.x[3].y() = std::nextafter(c.x[3].y(), 1.0); }));
  EXPECT_TRUE(changed([](State& c) { c.v[0].x() += 1e-12; }));
  EXPECT_TRUE(changed([](State& c) { c.w[5].z() += 1e-9; }));
  EXPECT_TRUE(changed([](State& c) { c.force[1].z() += 1e-12; }));
  EXPECT_TRUE(changed([](State& c) { c.torque[2].x() += 1e-15; }));
  EXPECT_TRUE(changed([](State& c) { c.time += 1e-9; }));
  EXPECT_TRUE(changed([](State& c) { c.wall_spring[0].x() += 1e-12; }));
  EXPECT_TRUE(changed([](State& c) { c.travel[7].x() += 1e-12; }));
  EXPECT_TRUE(changed([](State& c) {
    for (std::size_t p = 0; p < c.contacts.size(); ++p) {
      if (c.contacts.spring[p].squaredNorm() > 0.0) {
        c.contacts.spring[p].x() *= 1.0 + 1e-9;
        return;
      }
    }
    ADD_FAILURE() << "no pair with a spring to perturb";
  }));
}

}  // namespace
}  // namespace qs::core
