// The film's clock end to end: --fps is the playback rate and --duration (or --speed) how the
// run's simulated time maps onto film seconds, so the frame count is what was asked for.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/test_util.h"

namespace qs::app {
namespace {

using namespace qs::app::testing;

int framesIn(const std::string& dir) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/frames")) n += e.path().extension() == ".png";
  return n;
}

TEST(Film, FpsAndDurationGiveTheFrameCount) {
  const std::string dir = scratch("film");
  const std::string common = " --until 0.02 --frames --size 160x90 --set specimen.cache_dir=" + specimenCache();
  // 0.02 s over a 2 s film at 25 frames/s: 50 intervals of 0.4 ms, the first frame at t = 0.
  ASSERT_EQ(shell(program() + " run demo --fps 25 --duration 2 --out " + dir + "/a" + common, dir + "/a.txt"), 0)
      << slurp(dir + "/a.txt");
  EXPECT_EQ(framesIn(dir + "/a"), 51);
  EXPECT_NE(slurp(dir + "/a.txt").find("a 2.04 s film at 25 frames/s"), std::string::npos) << slurp(dir + "/a.txt");
  // 10 ms of simulated time per film second at 10 frames/s: a frame every millisecond.
  ASSERT_EQ(shell(program() + " run demo --fps 10 --speed 0.01 --out " + dir + "/b" + common, dir + "/b.txt"), 0)
      << slurp(dir + "/b.txt");
  EXPECT_EQ(framesIn(dir + "/b"), 21);
  // Left to itself the film lasts ten seconds.
  ASSERT_EQ(shell(program() + " run demo --out " + dir + "/c" + common, dir + "/c.txt"), 0) << slurp(dir + "/c.txt");
  EXPECT_EQ(framesIn(dir + "/c"), 251);
  EXPECT_EQ(shell(program() + " run demo --speed 1 --duration 2 --out " + dir + "/d" + common, dir + "/d.txt"), 2);
  EXPECT_NE(slurp(dir + "/d.txt").find("--speed and --duration"), std::string::npos) << slurp(dir + "/d.txt");
}

}  // namespace
}  // namespace qs::app
