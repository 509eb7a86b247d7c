// Checkpoints: a run killed (SIGKILL) after it wrote a checkpoint, or at random moments while it
// writes them, and resumed with --resume ends in exactly the bytes of an unbroken run (state,
// controller and history; the replay file too), and in-process a save / load / continue equals continuing.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <random>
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

// `quicksand run demo` into `out` to `until`, checkpointing every `steps` steps, started beside
// the test so that it can be killed; its pid (0 if it could not start).
pid_t spawnDemo(const std::string& out, const std::string& until, int steps) {
  std::vector<std::string> args = {program(), "run", "demo", "--out", out, "--until", until,
                                   "--set", "time.checkpoint_steps=" + std::to_string(steps), "--set",
                                   "specimen.cache_dir=" + specimenCache()};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  return posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0 ? pid : 0;
}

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
  const pid_t pid = spawnDemo(out, "0.05", 500);
  ASSERT_GT(pid, 0);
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
  // The replay file too: the records past the checkpoint (a torn one among them, perhaps) were
  // cut and written again, none twice.
  EXPECT_TRUE(slurp(dir + "/full/replay.qsr") == slurp(out + "/replay.qsr")) << "replay files differ";
}


// kill -9 at random moments of a run that checkpoints every 10 steps (a hundred checkpoints in
// all), every other time as soon as a checkpoint's temporary file is there (inside its write):
// the checkpoint on disk is always a whole one (its checksum holds, or --resume would refuse
// it), and the resumed run ends in the bytes of the unbroken one. The moments are counted in the
// run's own checkpoints (after a random number of them, then a random fraction of a
// checkpoint's interval), not in time, so a machine slowed by other work moves them with it.
TEST(Resume, KilledAtRandomWhileCheckpointingKeepsAWholeCheckpoint) {
  const std::string dir = scratch("resume-kill-random");
  const std::string common = " --until 0.008 --set time.checkpoint_steps=10 --set specimen.cache_dir=" + specimenCache();
  ASSERT_EQ(shell(program() + " run demo --until 0.001 --out " + dir + "/warm --set specimen.cache_dir=" + specimenCache(),
                  dir + "/w.txt"),
            0)
      << slurp(dir + "/w.txt");
  ASSERT_EQ(shell(program() + " run demo --out " + dir + "/full" + common, dir + "/full.txt"), 0) << slurp(dir + "/full.txt");
  const std::string full_ckpt = slurp(dir + "/full/checkpoint.qs");
  const std::string full_history = slurp(dir + "/full/history.csv");
  ASSERT_FALSE(full_ckpt.empty());

  // A checkpoint's identity on disk: each write renames a new file over it.
  const auto stamp = [](const std::string& path) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0) return std::array<long, 3>{0, 0, 0};
    return std::array<long, 3>{static_cast<long>(st.st_ino), st.st_mtim.tv_sec, st.st_mtim.tv_nsec};
  };
  std::mt19937 rng(20261217);
  int killed = 0, mid_write = 0, resumed = 0;
  for (int attempt = 0; attempt < 20; ++attempt) {
    const std::string out = dir + "/try" + std::to_string(attempt);
    std::filesystem::create_directories(out);
    const pid_t pid = spawnDemo(out, "0.008", 10);
    ASSERT_GT(pid, 0);
    // After the first checkpoint, `wait` more of them (of the hundred), polled every 0.1 ms.
    const int wait = std::uniform_int_distribution<int>(0, 60)(rng);
    const std::string ckpt = out + "/checkpoint.qs";
    std::array<long, 3> last{0, 0, 0};
    int seen = -1;
    bool ended = false;
    for (int poll = 0; poll < 1200000 && seen < wait && !ended; ++poll) {
      const std::array<long, 3> now = stamp(ckpt);
      if (now[0] != 0 && now != last) last = now, ++seen;
      ended = waitpid(pid, nullptr, WNOHANG) == pid;
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    if (ended) continue;  // it finished first
    ASSERT_GE(seen, 0) << "no checkpoint appeared";
    // Every other try waits from there for a checkpoint's temporary to appear and kills the run
    // in the middle of writing it; the others, after up to a third of a checkpoint's interval.
    const auto writing = [&] {
      std::error_code ec;
      for (const auto& e : std::filesystem::directory_iterator(out, ec)) {
        if (e.path().filename().string().rfind("checkpoint.qs.tmp.", 0) == 0) return true;
      }
      return false;
    };
    if (attempt % 2 == 1) {
      for (int spin = 0; spin < 200000 && !writing(); ++spin) {
      }
    } else {
      std::this_thread::sleep_for(std::chrono::microseconds(std::uniform_int_distribution<int>(0, 2000)(rng)));
    }
    int status = 0;
    if (kill(pid, SIGKILL) != 0 || waitpid(pid, &status, 0) != pid || !WIFSIGNALED(status)) {
      continue;  // it finished first
    }
    ++killed;
    for (const auto& e : std::filesystem::directory_iterator(out)) {
      if (e.path().filename().string().rfind("checkpoint.qs.tmp.", 0) == 0) ++mid_write;
    }
    SCOPED_TRACE("attempt " + std::to_string(attempt) + ", killed after " + std::to_string(seen) + " more checkpoints");
    ASSERT_TRUE(std::filesystem::exists(ckpt));
    ASSERT_EQ(shell(program() + " run demo --resume --out " + out + common, out + "/resumed.txt"), 0)
        << slurp(out + "/resumed.txt");
    EXPECT_TRUE(full_ckpt == slurp(out + "/checkpoint.qs")) << "final checkpoints differ";
    EXPECT_EQ(full_history, slurp(out + "/history.csv"));
    ++resumed;
  }
  std::printf("killed %d of 20 runs, %d inside a checkpoint's write; %d resumed bit for bit\n", killed, mid_write,
              resumed);
  EXPECT_GE(killed, 15);
  EXPECT_GE(resumed, 12);
  EXPECT_GE(mid_write, 3);
}

}  // namespace
}  // namespace qs::app
