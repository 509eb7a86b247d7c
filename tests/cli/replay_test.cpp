// replay.qsr end to end: a short demo run writes one record per history row whose last equals
// the run's final state (its checkpoint) to float precision; a torn tail is read up to the last
// whole record; a flipped bit is caught by the record's checksum; a foreign file is refused
// naming it; a run resumed from an earlier checkpoint than the file's end writes no time twice
// and misses none, ending in the bytes of the unbroken run's file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/io/checkpoint.h"
#include "app/io/replay_file.h"
#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/error.h"
#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

const std::string kCache = " --set specimen.cache_dir=" + specimenCache();

// `quicksand run demo` into dir to `until` seconds; the run's log on failure.
void runDemo(const std::string& dir, const std::string& until, const std::string& extra = "") {
  const std::string log = dir + ".log";
  ASSERT_EQ(shell(program() + " run demo --out " + dir + " --until " + until + kCache + extra, log), 0)
      << slurp(log);
}

// The run's final state, from the checkpoint it wrote as it ended.
Simulation finalState(const std::string& dir) {
  Simulation sim = openSimulation(readScenario(dir + "/scenario.toml", {}));
  readCheckpoint(sim, dir + "/checkpoint.qs");
  return sim;
}

// A 5 ms demo run's replay file: its path, its bytes and what it reads as.
struct ShortRun {
  std::string path, bytes;
  ReplayData whole;
};
ShortRun shortRun(const std::string& name) {
  const std::string dir = scratch(name) + "/run";
  runDemo(dir, "0.005");
  ShortRun r;
  r.path = dir + "/" + kReplayFileName;
  r.bytes = slurp(r.path);
  r.whole = readReplay(r.path);
  return r;
}

// readReplay(path) throws InputError with `needle` in its message.
void expectRefused(const std::string& path, const std::string& needle) {
  try {
    readReplay(path);
    ADD_FAILURE() << path << " was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

TEST(Replay, LastRecordIsTheRunsFinalState) {
  const std::string dir = scratch("replay-final") + "/run";
  runDemo(dir, "0.02");
  const ReplayData d = readReplay(dir + "/" + kReplayFileName);
  EXPECT_EQ(d.problem, "");
  const Simulation sim = finalState(dir);
  ASSERT_FALSE(d.records.empty());
  EXPECT_EQ(d.header.scenario_name, "demo");
  ASSERT_EQ(d.header.n_elements, sim.state.size());
  ASSERT_TRUE(d.header.fluid);
  EXPECT_EQ(d.header.grid.n, sim.model.fluid.grid.n);
  const ReplayRecord& last = d.records.back();
  EXPECT_EQ(last.step, sim.state.step);
  EXPECT_EQ(last.time, sim.state.time);
  EXPECT_EQ(last.phase, static_cast<int>(sim.control.phase));
  // Positions, travel and pressures are the final state's rounded to float: equal to float's
  // precision, which is what "the same state" means for a float32 record.
  for (std::size_t i = 0; i < sim.state.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_EQ(last.x[3 * i + a], static_cast<float>(sim.state.x[i][a])) << "element " << i;
      ASSERT_EQ(last.travel[3 * i + a], static_cast<float>(sim.state.travel[i][a])) << "element " << i;
    }
    ASSERT_EQ(last.type[i], static_cast<std::uint8_t>(sim.state.type[i]));
    ASSERT_EQ(d.header.radius[i], static_cast<float>(sim.state.radius[i]));
  }
  ASSERT_EQ(last.pressure.size(), sim.state.fluid.pressure.size());
  for (std::size_t c = 0; c < last.pressure.size(); ++c) {
    ASSERT_EQ(last.pressure[c], static_cast<float>(sim.state.fluid.pressure[c])) << "cell " << c;
  }
  // One record per history row, at the rows' times.
  const Csv h = readCsv(dir + "/history.csv");
  const std::vector<double> t = h.column("time");
  ASSERT_EQ(d.records.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) EXPECT_NEAR(d.records[k].time, t[k], 1e-9) << "row " << k;
}

TEST(Replay, TornTailIsReadUpToTheLastWholeRecord) {
  const ShortRun run = shortRun("replay-torn");
  ASSERT_GE(run.whole.records.size(), 3u);
  const std::size_t n = run.whole.records.size();
  // Cut in the middle of the last record, and inside its length.
  const std::uint64_t last_start = run.whole.record_end[n - 2];
  for (const std::uint64_t cut : {last_start + (run.bytes.size() - last_start) / 2, last_start + 3}) {
    writeBytes(run.path, run.bytes.substr(0, cut));
    const ReplayData d = readReplay(run.path);
    EXPECT_EQ(d.records.size(), n - 1) << "cut at " << cut;
    EXPECT_NE(d.problem.find("cut short"), std::string::npos) << d.problem;
    EXPECT_EQ(d.records.back().step, run.whole.records[n - 2].step);
  }
  // A header cut short is no replay at all.
  writeBytes(run.path, run.bytes.substr(0, run.whole.header_end - 5));
  EXPECT_THROW(readReplay(run.path), InputError);
}

TEST(Replay, FlippedBitIsCaughtByTheChecksum) {
  const ShortRun run = shortRun("replay-flip");
  ASSERT_GE(run.whole.records.size(), 4u);
  // A bit in the middle of the third record (a position or a pressure).
  std::string flipped = run.bytes;
  const std::uint64_t mid = (run.whole.record_end[1] + run.whole.record_end[2]) / 2;
  flipped[mid] = static_cast<char>(flipped[mid] ^ 0x10);
  writeBytes(run.path, flipped);
  const ReplayData d = readReplay(run.path);
  EXPECT_EQ(d.records.size(), 2u);
  EXPECT_NE(d.problem.find("record 3"), std::string::npos) << d.problem;
  EXPECT_NE(d.problem.find("checksum"), std::string::npos) << d.problem;
  // In the header: the whole file is refused, naming it.
  flipped = run.bytes;
  flipped[20] = static_cast<char>(flipped[20] ^ 0x01);
  writeBytes(run.path, flipped);
  expectRefused(run.path, run.path);
  // Another kind of file.
  writeBytes(run.path, "time,phase\n0,1\n");
  expectRefused(run.path, "not a quicksand replay file");
}

TEST(Replay, ResumedRunWritesEveryTimeOnce) {
  const std::string dir = scratch("replay-resume");
  runDemo(dir + "/warm", "0.001");  // the specimen cached, so that both runs start from one file
  runDemo(dir + "/full", "0.012");
  // Ended at 0.006 s (its checkpoint there), resumed to 0.012 s ...
  runDemo(dir + "/resumed", "0.006");
  const std::string early_ckpt = slurp(dir + "/resumed/checkpoint.qs");
  runDemo(dir + "/resumed", "0.012", " --resume");
  const std::string full = slurp(dir + "/full/" + kReplayFileName);
  EXPECT_TRUE(full == slurp(dir + "/resumed/" + kReplayFileName)) << "resumed replay differs from the unbroken one";
  // ... and again from the early checkpoint, with the file holding records past it (as after a
  // crash between checkpoints): those are cut and written once more.
  writeBytes(dir + "/resumed/checkpoint.qs", early_ckpt);
  runDemo(dir + "/resumed", "0.012", " --resume");
  const ReplayData d = readReplay(dir + "/resumed/" + kReplayFileName);
  const ReplayData f = readReplay(dir + "/full/" + kReplayFileName);
  ASSERT_EQ(d.records.size(), f.records.size());
  for (std::size_t k = 0; k < d.records.size(); ++k) {
    EXPECT_EQ(d.records[k].time, f.records[k].time) << "record " << k;
    if (k > 0) {
      EXPECT_GT(d.records[k].step, d.records[k - 1].step) << "record " << k;
    }
  }
  EXPECT_TRUE(full == slurp(dir + "/resumed/" + kReplayFileName));
}

TEST(Replay, NoReplayWritesNone) {
  const std::string dir = scratch("replay-none") + "/run";
  runDemo(dir, "0.002", " --no-replay");
  EXPECT_FALSE(std::filesystem::exists(dir + "/" + kReplayFileName));
}

}  // namespace
}  // namespace qs::app
