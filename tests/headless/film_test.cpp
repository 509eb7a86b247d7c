// The film's clock end to end: --fps is the playback rate and --duration (or --speed) how the
// run's simulated time maps onto film seconds, so the frame count is what was asked for.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <regex>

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

// --range auto-run: the run measures every frame's values, then draws them all in the range
// over the run. Drawn again with that range given as --range LO:HI, the frames are the same
// bytes (the second pass replays the same states), and the range holds every frame's values:
// the grains' speed starts at rest and peaks later, so the first frame's own range (the default
// for speed) is narrower.
TEST(Film, RangeOverTheRunIsTheRangeOfEveryFrame) {
  const std::string dir = scratch("film-range");
  const std::string common = " --until 0.004 --frames --size 160x90 --layout view --fps 10 --speed 0.01"
                             " --color-by speed --set specimen.cache_dir=" + specimenCache();
  ASSERT_EQ(shell(program() + " run demo --range auto-run --out " + dir + "/a" + common, dir + "/a.txt"), 0)
      << slurp(dir + "/a.txt");
  const std::string log = slurp(dir + "/a.txt");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex("drawing (\\d+) frames in the run's range ([-0-9.e+]+) to ([-0-9.e+]+)")))
      << log;
  EXPECT_EQ(std::stoi(m[1]), framesIn(dir + "/a"));
  EXPECT_EQ(framesIn(dir + "/a"), 5);  // t = 0, 1, 2, 3, 4 ms
  const double lo = std::stod(m[2]), hi = std::stod(m[3]);
  EXPECT_GE(lo, 0.0);
  EXPECT_GT(hi, lo);
  // The same frames from the range given outright (the log prints every digit).
  const std::string range = " --range " + std::string(m[2]) + ":" + std::string(m[3]);
  ASSERT_EQ(shell(program() + " run demo" + range + " --out " + dir + "/b" + common, dir + "/b.txt"), 0)
      << slurp(dir + "/b.txt");
  EXPECT_EQ(framesIn(dir + "/b"), 5);
  const std::string a = slurp(dir + "/a/frames/frame_00004.png"), b = slurp(dir + "/b/frames/frame_00004.png");
  EXPECT_EQ(a, b) << "the second pass drew other states or another range";
  // The first frame's own range, the default for speed, differs from the run's.
  ASSERT_EQ(shell(program() + " run demo --out " + dir + "/c" + common, dir + "/c.txt"), 0) << slurp(dir + "/c.txt");
  EXPECT_NE(slurp(dir + "/c/frames/frame_00004.png"), a);
  // Each frame its own range.
  ASSERT_EQ(shell(program() + " run demo --range auto --out " + dir + "/d" + common, dir + "/d.txt"), 0)
      << slurp(dir + "/d.txt");
  EXPECT_EQ(framesIn(dir + "/d"), 5);
  EXPECT_EQ(shell(program() + " run demo --range auto-runs --out " + dir + "/e" + common, dir + "/e.txt"), 2);
}

}  // namespace
}  // namespace qs::app
