// The window's control logic without a window (app/controls.h, app/sim_thread.h's edit mapping):
// play/pause, single step, speed, reset, edits queued and applied between steps with a log, and
// picking from a screen point through the camera.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <vector>

#include "app/gui/controls.h"
#include "app/gui/sim_thread.h"
#include "render/camera.h"

namespace qs::app {
namespace {

TEST(Controls, PlayPauseAndSingleStep) {
  Controls c;
  ASSERT_TRUE(c.flat_out);  // the window steps as fast as a headless run unless slowed
  ASSERT_TRUE(c.playing);
  EXPECT_TRUE(takeChunk(c).flat_out);
  c.flat_out = false;
  c.steps_per_frame = 20;
  EXPECT_FALSE(takeChunk(c).flat_out);
  EXPECT_EQ(takeChunk(c).steps, 20);  // playing: a frame's worth per chunk
  EXPECT_EQ(takeChunk(c).steps, 20);
  togglePlay(c);
  EXPECT_FALSE(c.playing);
  EXPECT_EQ(takeChunk(c).steps, 0);  // paused: nothing
  requestSingleStep(c);
  requestSingleStep(c);
  EXPECT_FALSE(c.playing);
  EXPECT_EQ(takeChunk(c).steps, 2);  // the requested single steps, once
  EXPECT_EQ(takeChunk(c).steps, 0);
  togglePlay(c);
  EXPECT_TRUE(c.playing);
  requestSingleStep(c);  // single step while playing pauses first
  EXPECT_FALSE(c.playing);
  EXPECT_EQ(takeChunk(c).steps, 1);
}

TEST(Controls, SpeedWalksTheLadderAndClamps) {
  Controls c;
  speedUp(c);  // flat out is the top
  EXPECT_TRUE(c.flat_out);
  speedDown(c);  // slowed to the ladder's top rung
  EXPECT_FALSE(c.flat_out);
  EXPECT_EQ(c.steps_per_frame, kSpeedLadder[std::size(kSpeedLadder) - 1]);
  c.steps_per_frame = 1;
  speedDown(c);
  EXPECT_EQ(c.steps_per_frame, 1);
  speedUp(c);
  EXPECT_EQ(c.steps_per_frame, 2);
  speedUp(c);
  EXPECT_EQ(c.steps_per_frame, 5);
  speedDown(c);
  EXPECT_EQ(c.steps_per_frame, 2);
  for (int i = 0; i < 40; ++i) speedUp(c);
  EXPECT_EQ(c.steps_per_frame, kSpeedLadder[std::size(kSpeedLadder) - 1]);
  EXPECT_TRUE(c.flat_out);
  c.flat_out = false;
  c.steps_per_frame = 30;  // off the ladder (from --steps-per-frame)
  speedUp(c);
  EXPECT_EQ(c.steps_per_frame, 50);
  c.steps_per_frame = 30;
  speedDown(c);
  EXPECT_EQ(c.steps_per_frame, 20);
}

TEST(Controls, ResetAndSwitchAreTakenOnce) {
  Controls c;
  requestReset(c);
  requestRestartPacked(c);
  requestScenario(c, "sand-boiling");
  Chunk k = takeChunk(c);
  EXPECT_TRUE(k.reset);
  EXPECT_TRUE(k.restart_packed);
  EXPECT_EQ(k.switch_to, "sand-boiling");
  k = takeChunk(c);
  EXPECT_FALSE(k.reset);
  EXPECT_FALSE(k.restart_packed);
  EXPECT_TRUE(k.switch_to.empty());
}

TEST(Controls, EditsQueueUntilTakenLatestValueWins) {
  Controls c;
  queueEdit(c, {"cyclic.amplitude", 1e-3});
  queueEdit(c, {"water.bulk_modulus", 1e8});
  queueEdit(c, {"cyclic.amplitude", 2e-3});  // the slider moved again before the step boundary
  ASSERT_EQ(c.pending.size(), 2u);
  // A chunk does not consume edits; the physics thread takes them at the step boundary.
  takeChunk(c);
  ASSERT_EQ(c.pending.size(), 2u);
  const std::vector<ParamEdit> edits = takeEdits(c);
  EXPECT_TRUE(c.pending.empty());
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_EQ(edits[0].key, "cyclic.amplitude");
  EXPECT_DOUBLE_EQ(edits[0].value, 2e-3);
  EXPECT_EQ(edits[1].key, "water.bulk_modulus");
}

TEST(Controls, EditsAppliedToLiveParametersAndLogged) {
  LiveParameters live;
  const LiveParameters before = live;
  std::vector<std::string> log;
  const std::vector<ParamEdit> edits = {{"cyclic.amplitude", 4e-4},
                                        {"cyclic.period", 0.1},
                                        {"cyclic.confining_pressure", 30e3},
                                        {"cyclic.vertical_stress", 25e3},
                                        {"water.permeability_z", 1e-3},
                                        {"water.bulk_modulus", 1e8},
                                        {"contact.friction", 0.3},
                                        {"boiling.injection_on", 0.0},
                                        {"boiling.injection_l", 3.0},
                                        {"no.such_key", 1.0},
                                        {"cyclic.period", -1.0}};
  applyEdits(edits, 0.125, [&](const ParamEdit& e) { return applyLiveEdit(live, e); }, log);
  EXPECT_DOUBLE_EQ(live.amplitude, 4e-4);
  EXPECT_DOUBLE_EQ(live.period, 0.1);  // the refused negative period left it
  EXPECT_DOUBLE_EQ(live.confining_pressure, 30e3);
  EXPECT_DOUBLE_EQ(live.vertical_stress, 25e3);
  EXPECT_DOUBLE_EQ(live.permeability[2], 1e-3);
  EXPECT_DOUBLE_EQ(live.permeability[0], before.permeability[0]);
  EXPECT_DOUBLE_EQ(live.bulk_modulus, 1e8);
  EXPECT_DOUBLE_EQ(live.friction, 0.3);
  EXPECT_FALSE(live.injection_on);
  EXPECT_EQ(live.injection_cell[2], 3);
  ASSERT_EQ(log.size(), edits.size());
  EXPECT_NE(log[0].find("t = 0.1250 s"), std::string::npos);
  EXPECT_NE(log[0].find("cyclic.amplitude"), std::string::npos);
  EXPECT_EQ(log[0].find("refused"), std::string::npos);
  EXPECT_NE(log[9].find("refused"), std::string::npos);
  EXPECT_NE(log[10].find("refused"), std::string::npos);
}

}  // namespace
}  // namespace qs::app

namespace qs::app {
namespace {

// Waits (up to 60 s) for a snapshot that satisfies `pred`, taking every published one.
template <class Pred>
bool waitFor(SimThread& sim, Snapshot& s, Pred pred) {
  for (int i = 0; i < 60000; ++i) {
    if (sim.takeSnapshot(s) && pred(s)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// The physics thread with the real demo Simulation: an edit made while paused is applied at the
// next step boundary without stepping, the model takes it on the next step, a single step is one
// step, and reset returns to step 0 as a new generation.
TEST(SimThread, EditsApplyBetweenStepsSingleStepAndReset) {
  SimThread sim("demo", {}, 1);
  Snapshot s;
  ASSERT_TRUE(waitFor(sim, s, [](const Snapshot& x) { return x.serial >= 1; }));
  EXPECT_EQ(s.sim.state.step, 0);
  const std::uint64_t gen0 = s.generation;
  sim.withControls([](Controls& c) {
    c.playing = false;
    queueEdit(c, {"cyclic.amplitude", 4.0e-4});
  });
  ASSERT_TRUE(waitFor(sim, s, [](const Snapshot& x) { return !x.edit_log.empty(); }));
  EXPECT_DOUBLE_EQ(s.sim.live.amplitude, 4.0e-4);
  EXPECT_EQ(s.sim.state.step, 0);  // applied at the boundary, no step taken
  EXPECT_NE(s.edit_log.back().find("cyclic.amplitude"), std::string::npos);

  sim.withControls(requestSingleStep);
  sim.requestFrame();
  ASSERT_TRUE(waitFor(sim, s, [](const Snapshot& x) { return x.sim.state.step >= 1; }));
  EXPECT_EQ(s.sim.state.step, 1);
  EXPECT_DOUBLE_EQ(s.sim.applied.amplitude, 4.0e-4);  // the model holds it after the step

  // Paused: granting frames runs nothing.
  for (int i = 0; i < 5; ++i) sim.requestFrame();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  Snapshot later;
  if (sim.takeSnapshot(later)) s = later;
  EXPECT_EQ(s.sim.state.step, 1);

  sim.withControls(requestReset);
  ASSERT_TRUE(waitFor(sim, s, [&](const Snapshot& x) { return x.generation != gen0; }));
  EXPECT_EQ(s.sim.state.step, 0);
}

}  // namespace
}  // namespace qs::app
