// The film layout end to end: a short demo run with --layout plots writes frames of the size
// asked for, with text in the caption, plot curves on the right and the view on the left; a
// --layout the program does not know exits 2 before anything is packed; and the caption keeps
// its numbers whole however narrow it wraps.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "app/headless/film_frame.h"
#include "tests/test_util.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#include <stb/stb_image.h>

namespace qs::app {
namespace {

using namespace qs::app::testing;

struct Png {
  int w = 0, h = 0;
  std::vector<unsigned char> rgb;
  const unsigned char* at(int x, int y) const { return rgb.data() + 3 * (static_cast<std::size_t>(y) * w + x); }
};

Png readPng(const std::string& path) {
  Png p;
  int n = 0;
  unsigned char* d = stbi_load(path.c_str(), &p.w, &p.h, &n, 3);
  if (d) p.rgb.assign(d, d + static_cast<std::size_t>(p.w) * p.h * 3);
  stbi_image_free(d);
  return p;
}

// Pixels in [x0, x1) x [y0, y1) that differ from the frame's background (its top-left pixel)
// by more than `by` in some channel.
int differing(const Png& p, int x0, int y0, int x1, int y1, int by) {
  const unsigned char* bg = p.at(0, 0);
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const unsigned char* q = p.at(x, y);
      n += std::abs(q[0] - bg[0]) > by || std::abs(q[1] - bg[1]) > by || std::abs(q[2] - bg[2]) > by;
    }
  }
  return n;
}

TEST(FilmLayout, DemoFramesHaveCaptionViewAndPlots) {
  const std::string dir = scratch("film-layout");
  // 0.02 s at 100 frames per simulated second: frames at 0, 0.01 and 0.02 s.
  const std::string cmd = program() + " run demo --until 0.02 --frames --layout plots --size 1280x720 --fps 1 --speed 0.01"
                          " --set specimen.cache_dir=" + specimenCache() + " --out " + dir + "/run";
  ASSERT_EQ(shell(cmd, dir + "/log.txt"), 0) << slurp(dir + "/log.txt");
  const Png last = readPng(dir + "/run/frames/frame_00002.png");
  ASSERT_EQ(last.w, 1280);
  ASSERT_EQ(last.h, 720);
  // The caption's band (the top 50 rows): bright text pixels.
  EXPECT_GT(differing(last, 0, 0, 1280, 50, 120), 500);
  // The plots (the right 40 %): frames, ticks, curves.
  EXPECT_GT(differing(last, 790, 60, 1280, 720, 60), 5000);
  // Each of the four plot quarters has something drawn.
  for (int q = 0; q < 4; ++q) {
    const int x0 = 780 + (q % 2) * 250, y0 = 70 + (q / 2) * 325;
    EXPECT_GT(differing(last, x0, y0, x0 + 240, y0 + 310, 60), 500) << "plot " << q;
  }
  // The view (the left part): the specimen's grains.
  EXPECT_GT(differing(last, 0, 60, 660, 660, 30), 20000);
}

TEST(FilmLayout, UnknownLayoutExitsTwoBeforePacking) {
  const std::string dir = scratch("film-layout-bad");
  const std::string cache = dir + "/cache";
  std::filesystem::create_directories(cache);
  const std::string common = " --set specimen.cache_dir=" + cache + " --out " + dir + "/run";
  EXPECT_EQ(shell(program() + " run demo --frames --layout poster" + common, dir + "/a.txt"), 2);
  EXPECT_NE(slurp(dir + "/a.txt").find("--layout poster"), std::string::npos) << slurp(dir + "/a.txt");
  EXPECT_EQ(shell(program() + " run demo --layout plots" + common, dir + "/b.txt"), 2);
  EXPECT_NE(slurp(dir + "/b.txt").find("only with --frames"), std::string::npos) << slurp(dir + "/b.txt");
  // Nothing packed, nothing run.
  EXPECT_TRUE(std::filesystem::is_empty(cache));
  EXPECT_FALSE(std::filesystem::exists(dir + "/run/history.csv"));
}

TEST(FilmLayout, LayoutWordsAndTheWidthThatChoosesThePlots) {
  FrameLayout l = FrameLayout::kView;
  ASSERT_TRUE(parseFrameLayout("auto", l));
  EXPECT_EQ(l, FrameLayout::kAuto);
  EXPECT_FALSE(parseFrameLayout("poster", l));
  EXPECT_TRUE(usesFilmLayout(FrameLayout::kAuto, 1280));
  EXPECT_FALSE(usesFilmLayout(FrameLayout::kAuto, 640));
  EXPECT_TRUE(usesFilmLayout(FrameLayout::kPlots, 640));
  EXPECT_FALSE(usesFilmLayout(FrameLayout::kView, 1920));
}

TEST(FilmLayout, GeometryTilesTheFrame) {
  render::Font font;
  const FilmGeometry g = filmGeometry(1280, 720, font);
  EXPECT_NEAR(g.view.w + g.bar.w, 0.6 * 1280, 1.0);
  EXPECT_LE(g.caption.bottom(), g.view.y);
  EXPECT_LE(g.view.bottom(), g.scale.y);
  EXPECT_LE(g.scale.bottom(), 720);
  for (const render::PixelRect& p : g.plots) {
    EXPECT_GE(p.x, g.bar.right());
    EXPECT_LE(p.right(), 1280);
    EXPECT_LE(p.bottom(), 720);
    EXPECT_GT(p.w, 200);
  }
}

TEST(FilmLayout, CaptionKeepsItsNumbersWhole) {
  Simulation sim;
  sim.scenario.procedure = Procedure::kCyclicTorsion;
  sim.scenario.cycles = 10;
  sim.control.phase = Phase::kLoading;
  sim.control.liquefied = true;
  sim.control.shear_phase = 2.0 * std::numbers::pi * 3.4;
  sim.control.sigma_v0 = 2e4;
  HistoryRow r;
  r.time = 0.4123;
  r.r_u = 0.934;
  sim.history.rows.push_back(r);
  const std::string caption = filmCaption(sim);
  const std::string nbsp = "\u00a0";
  for (const std::string& piece : {"t" + nbsp + "=" + nbsp + "0.412" + nbsp + "s", "cycle" + nbsp + "3.4" + nbsp + "of" + nbsp + "10",
                                   "r_u" + nbsp + "=" + nbsp + "0.93", std::string("liquefied")}) {
    EXPECT_NE(caption.find(piece), std::string::npos) << piece << " in " << caption;
  }
  render::Font font;
  for (float w : {120.0f, 300.0f, 700.0f}) {
    int found = 0;
    for (const std::string& line : render::wrapText(font, caption, 20.0f, w)) found += line.find("r_u" + nbsp + "=" + nbsp + "0.93") != std::string::npos;
    EXPECT_EQ(found, 1) << w;
  }
}

}  // namespace
}  // namespace qs::app
