// Checkpoints: a run killed (SIGKILL) after it wrote a checkpoint and resumed with --resume ends
// in exactly the bytes of an unbroken run (state, controller and history), and in-process a
// save / load / continue equals continuing.
#include <gtest/gtest.h>

#include <csignal>
#include <thread>

#include <spawn.h>
#include <unistd.h>

#include "app/io/checkpoint.h"
#include "app/io/history_csv.h"
#include "app/io/scenario_file.h"
#include "app/io/specimen_cache.h"
#include "app/sim/simulation.h"
#include "core/measure.h"
#include "tests/test_util.h"

extern char** environ;

namespace qs::app {
namespace {

using namespace qs::app::testing;

TEST(Resume, SaveLoadContinueEqualsContinue) {
  const std::string dir = scratch("resume-inproc");
  const Scenario s = readScenario("demo", {"specimen.cache_dir=" + specimenCache(), "time.end_time=0.05"});
  Simulation a = openSimulation(s);
  // Through the consolidation into the loading, so the plate motion and its phase are tested.
  advanceSimulation(a, 4000);
  writeCheckpoint(a, dir + "/checkpoint.qs");
  advanceSimulation(a, 600);

  Simulation b = openSimulation(s);
  readCheckpoint(b, dir + "/checkpoint.qs");
  advanceSimulation(b, 600);
  EXPECT_EQ(core::stateHash(a.state), core::stateHash(b.state));
  EXPECT_EQ(a.control.shear_phase, b.control.shear_phase);
  ASSERT_EQ(a.history.rows.size(), b.history.rows.size());
  EXPECT_EQ(historyLine(a.history.rows.back()), historyLine(b.history.rows.back()));
  EXPECT_EQ(a.state.step, b.state.step);
}

TEST(Resume, KilledRunResumesBitForBit) {
  const std::string dir = scratch("resume-kill");
  const std::string common = " --until 0.05 --set time.checkpoint_steps=500 --set specimen.cache_dir=" + specimenCache();
  // Make sure the specimen is cached so both runs start from the same file.
  ASSERT_EQ(shell(program() + " run demo --until 0.001 --out " + dir + "/warm" + common.substr(13), dir + "/w.txt"), 0)
      << slurp(dir + "/w.txt");
  ASSERT_EQ(shell(program() + " run demo --out " + dir + "/full" + common, dir + "/full.txt"), 0) << slurp(dir + "/full.txt");

  // The same run, killed once its second checkpoint is on disk.
  const std::string out = dir + "/killed";
  std::filesystem::create_directories(out);
  std::vector<std::string> args = {program(), "run", "demo", "--out", out, "--until", "0.05",
                                   "--set", "time.checkpoint_steps=500", "--set",
                                   "specimen.cache_dir=" + specimenCache()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
  bool killed = false;
  for (int i = 0; i < 6000; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const std::string h = slurp(out + "/history.csv");
    // history rows every 1 ms of 8e-6 s steps: after ~1500 steps there are > 12 rows.
    if (std::count(h.begin(), h.end(), '\n') > 14 && std::filesystem::exists(out + "/checkpoint.qs")) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(killed) << "the run ended before it could be killed";
  ASSERT_TRUE(WIFSIGNALED(status));
  ASSERT_EQ(shell(program() + " run demo --resume --out " + out + common, dir + "/resumed.txt"), 0)
      << slurp(dir + "/resumed.txt");
  const std::string full = slurp(dir + "/full/checkpoint.qs");
  ASSERT_FALSE(full.empty());
  EXPECT_TRUE(full == slurp(out + "/checkpoint.qs")) << "final checkpoints differ";
  EXPECT_EQ(slurp(dir + "/full/history.csv"), slurp(out + "/history.csv"));
}

}  // namespace
}  // namespace qs::app
