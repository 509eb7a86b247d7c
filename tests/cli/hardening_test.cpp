// What a hostile or careless user can do to a run, end to end: where a run ends, what a resumed
// run may change, damaged and impostor checkpoints, two runs into one folder, a specimen too big
// for the machine, cells too fine for the grains, and the message of a run that blows up.
#include <gtest/gtest.h>

#include <unistd.h>

#include <random>

#include "app/io/folder_lock.h"
#include "app/sim/error.h"
#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

std::string cache() { return " --set specimen.cache_dir=" + specimenCache(); }

double lastTime(const std::string& history) {
  const Csv h = readCsv(history);
  return h.rows.empty() ? -1.0 : h.rows.back()[h.col("time")];
}

// The end is checked every step: a run ends on the step that reaches --until (and the packing on
// the one that reaches packing.max_time), with a history row there, whatever the output interval.
TEST(Hardening, RunEndsOnTheStepThatReachesItsEnd) {
  const std::string dir = scratch("hard-end");
  ASSERT_EQ(shell(program() + " run demo --until 0.002 --set time.output_interval=0.05 --out " + dir + "/a" + cache(),
                  dir + "/a.txt"),
            0)
      << slurp(dir + "/a.txt");
  EXPECT_NEAR(lastTime(dir + "/a/history.csv"), 0.002, 1e-12);
  // A packing of its own (its own seed, so nothing cached) that the thresholds cannot end first.
  ASSERT_EQ(shell(program() + " run packing --set 'specimen.lattice=[2,2,3]' --set packing.max_time=0.0102 "
                                  "--set packing.min_time=0 --set packing.ke_threshold=0 --set time.output_interval=0.05 "
                                  "--out " + dir + "/p --set specimen.cache_dir=" + dir + "/specimens",
                  dir + "/p.txt"),
            0)
      << slurp(dir + "/p.txt");
  EXPECT_NEAR(lastTime(dir + "/p/history.csv"), 0.0102, 1e-9);
}

// A resumed run may change what leaves the physics alone and where the run ends; a finished run
// extended to a later end ends in the bytes of a run made to that end at once. Anything else is
// refused naming the key.
TEST(Hardening, ResumeExtendsARunAndNamesTheKeyItRefuses) {
  const std::string dir = scratch("hard-resume");
  const std::string common = " --set time.checkpoint_steps=700" + cache();
  ASSERT_EQ(shell(program() + " run demo --until 0.02 --out " + dir + "/whole" + common, dir + "/w.txt"), 0)
      << slurp(dir + "/w.txt");
  ASSERT_EQ(shell(program() + " run demo --until 0.01 --out " + dir + "/ext" + common, dir + "/e1.txt"), 0)
      << slurp(dir + "/e1.txt");
  // Extended on two threads: no bit changes.
  ASSERT_EQ(shell(program() + " run demo --resume --threads 2 --until 0.02 --out " + dir + "/ext" + common,
                  dir + "/e2.txt"),
            0)
      << slurp(dir + "/e2.txt");
  EXPECT_NE(slurp(dir + "/e2.txt").find("goes on to"), std::string::npos) << slurp(dir + "/e2.txt");
  EXPECT_EQ(slurp(dir + "/whole/history.csv"), slurp(dir + "/ext/history.csv"));

  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> refused = {
      {"--set contact.friction=0.3", "contact.friction = 0.5"},
      {"--set water.bulk_modulus=2.1e9", "water.bulk_modulus"},
      {"--until 0.01", "before the checkpoint's time"},
  };
  for (const Case& c : refused) {
    SCOPED_TRACE(c.args);
    const std::string log = dir + "/refused.txt";
    EXPECT_EQ(shell(program() + " run demo --resume --out " + dir + "/ext " + c.args + common, log), 2);
    EXPECT_NE(slurp(log).find(c.needle), std::string::npos) << slurp(log);
  }
}

// A checkpoint with any one bit flipped, cut short, or a link to /dev/zero is refused with exit 2
// before any of it is believed.
TEST(Hardening, DamagedCheckpointsAreRefused) {
  const std::string dir = scratch("hard-damaged");
  const std::string common = cache();
  ASSERT_EQ(shell(program() + " run demo --until 0.004 --out " + dir + "/run" + common, dir + "/r.txt"), 0)
      << slurp(dir + "/r.txt");
  const std::string good = slurp(dir + "/run/checkpoint.qs");
  ASSERT_GT(good.size(), 1000u);
  std::mt19937_64 rng(19);
  const auto resumeWith = [&](const std::string& bytes) {
    std::ofstream(dir + "/run/checkpoint.qs", std::ios::binary | std::ios::trunc) << bytes;
    return shell(program() + " run demo --resume --until 0.006 --out " + dir + "/run" + common, dir + "/log.txt");
  };
  for (int k = 0; k < 12; ++k) {
    std::string bad = good;
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, bad.size() - 1)(rng);
    bad[at] = static_cast<char>(bad[at] ^ (1 << (k % 8)));
    SCOPED_TRACE("bit " + std::to_string(k % 8) + " of byte " + std::to_string(at));
    EXPECT_EQ(resumeWith(bad), 2);
    EXPECT_NE(slurp(dir + "/log.txt").find("checkpoint.qs"), std::string::npos) << slurp(dir + "/log.txt");
  }
  EXPECT_EQ(resumeWith(good.substr(0, good.size() / 2)), 2);
  EXPECT_NE(slurp(dir + "/log.txt").find("damaged"), std::string::npos) << slurp(dir + "/log.txt");
  std::filesystem::remove(dir + "/run/checkpoint.qs");
  std::filesystem::create_symlink("/dev/zero", dir + "/run/checkpoint.qs");
  EXPECT_EQ(shell("timeout 60 " + program() + " run demo --resume --until 0.006 --out " + dir + "/run" + common,
                  dir + "/log.txt"),
            2);
  EXPECT_NE(slurp(dir + "/log.txt").find("not a regular file"), std::string::npos) << slurp(dir + "/log.txt");
  std::filesystem::remove(dir + "/run/checkpoint.qs");
  EXPECT_EQ(resumeWith(good), 0) << slurp(dir + "/log.txt");
}

// While one run writes into a folder, a second one into it is refused naming the first; the
// lock goes with its holder.
TEST(Hardening, ASecondRunIntoAFolderIsRefusedNamingTheFirst) {
  const std::string dir = scratch("hard-lock");
  {
    const FolderLock held(dir + "/run");
    EXPECT_EQ(shell(program() + " run demo --until 0.002 --out " + dir + "/run" + cache(), dir + "/log.txt"), 2);
    EXPECT_NE(slurp(dir + "/log.txt").find("pid " + std::to_string(::getpid())), std::string::npos)
        << slurp(dir + "/log.txt");
    EXPECT_THROW(FolderLock again(dir + "/run"), InputError);
  }
  EXPECT_EQ(shell(program() + " run demo --until 0.002 --out " + dir + "/run" + cache(), dir + "/log.txt"), 0)
      << slurp(dir + "/log.txt");
}

// Refused before anything is built: a specimen the machine cannot hold, cells too fine for the
// grains (before the minutes of packing: nothing is packed into the fresh cache), an impermeable
// skeleton.
TEST(Hardening, WhatCannotRunIsRefusedBeforeThePacking) {
  const std::string dir = scratch("hard-before");
  struct Case {
    std::string args, needle;
  };
  const std::vector<Case> cases = {
      {"--set 'specimen.lattice=[200,200,200]'", "would need about"},
      {"--set 'water.cells=[4,4,8]'", "'water.cells' = [4, 4, 8]"},
      {"--set 'water.cells=[7,4,4]'", "'water.cells' = [7, 4, 4]"},
      {"--set 'water.permeability=[1e-4,1e-4,0]'", "water.permeability"},
      {"--set packing.permeability=0", "packing.permeability"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    EXPECT_EQ(shell(program() + " run demo --until 0.002 --out " + dir + "/run " + c.args +
                        " --set specimen.cache_dir=" + dir + "/specimens",
                    dir + "/log.txt"),
              2);
    const std::string log = slurp(dir + "/log.txt");
    EXPECT_NE(log.find(c.needle), std::string::npos) << log;
    EXPECT_EQ(log.find("packing finished"), std::string::npos) << log;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/specimens"));
}

// A run that blows up before its first checkpoint says there is none (and exits 3); one that
// blows up after says where the last good one is.
TEST(Hardening, BlowUpSaysWhetherACheckpointIsKept) {
  const std::string dir = scratch("hard-blowup");
  // The specimen cached first, so that no packing (which checkpoints) runs before the test.
  ASSERT_EQ(shell(program() + " run demo --until 0.001 --out " + dir + "/warm" + cache(), dir + "/w.txt"), 0)
      << slurp(dir + "/w.txt");
  // A 1 m shear amplitude at 20 Hz throws the loading plate out of the region within steps of
  // the loading's start, 1000 steps into the test.
  const std::string wild = " --set cyclic.amplitude=1 --set cyclic.consolidation_time=0.004 "
                           "--set time.output_interval=2e-5 --out " + dir + "/run" + cache();
  ASSERT_EQ(shell(program() + " run demo --until 0.1 --set time.checkpoint_steps=100000" + wild, dir + "/a.txt"), 3)
      << slurp(dir + "/a.txt");
  EXPECT_NE(slurp(dir + "/a.txt").find("before its first checkpoint"), std::string::npos) << slurp(dir + "/a.txt");
  ASSERT_EQ(shell(program() + " run demo --until 0.1 --set time.checkpoint_steps=500" + wild, dir + "/b.txt"), 3)
      << slurp(dir + "/b.txt");
  EXPECT_NE(slurp(dir + "/b.txt").find("last good checkpoint is kept"), std::string::npos) << slurp(dir + "/b.txt");
}

}  // namespace
}  // namespace qs::app
