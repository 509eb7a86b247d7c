// The CPU canvas: TrueType text lands inside the box measure() gives and fills it to its right
// edge, the bitmap fallback does the same when the font file is missing, anti-aliased lines
// cover their endpoints and their width, translucent polylines blend once at their joints,
// and wrapping never breaks a no-break space.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "render/canvas.h"
#include "render/chart.h"

namespace qs::render {
namespace {

Image blank(int w, int h) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<std::size_t>(w) * h * 3, 0);
  return img;
}

bool lit(const Image& img, int x, int y) {
  const std::uint8_t* p = img.pixel(x, y);
  return p[0] || p[1] || p[2];
}

// The bounding box of the lit pixels: [x0, x1) x [y0, y1); x0 > x1 when none.
struct Ink {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  int count = 0;
};
Ink ink(const Image& img) {
  Ink k;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (!lit(img, x, y)) continue;
      k.x0 = std::min(k.x0, x);
      k.y0 = std::min(k.y0, y);
      k.x1 = std::max(k.x1, x + 1);
      k.y1 = std::max(k.y1, y + 1);
      ++k.count;
    }
  }
  return k;
}

const Color kWhite = {1.0f, 1.0f, 1.0f, 1.0f};

// Text drawn at (x, y) stays in [x, x + width) x [y, y + height) and reaches within `slack`
// pixels of the box's left and right edges (so the measured width is the drawn one).
void expectTextInItsBox(Font& font, const std::string& s, float px, int slack) {
  Image img = blank(400, 80);
  Canvas c(img, font);
  const float x = 20.0f, y = 15.0f;
  const TextBox box = font.measure(s, px);
  const float w = c.text(x, y, s, px, kWhite);
  EXPECT_EQ(w, box.width);
  const Ink k = ink(img);
  ASSERT_GT(k.count, 0) << s;
  EXPECT_GE(k.x0, x);
  EXPECT_GE(k.y0, y);
  EXPECT_LE(k.x1, x + box.width);
  EXPECT_LE(k.y1, y + box.height);
  EXPECT_LE(k.x0, x + slack) << "ink starts late";
  EXPECT_GE(k.x1, x + box.width - slack) << "measured wider than drawn";
  // Descenders reach below the baseline, capitals far above it.
  EXPECT_GT(k.y1, y + box.baseline) << s;
  EXPECT_LT(k.y0, y + 0.5f * box.baseline);
}

TEST(Canvas, TrueTypeTextStaysInItsMeasuredBox) {
  Font font;
  if (!font.trueType()) GTEST_SKIP() << kDefaultFontPath << " is missing (fonts-dejavu-core)";
  expectTextInItsBox(font, "Hg 5 mm (kPa) qj", 18.0f, 3);
  expectTextInItsBox(font, "\u03c4 vs p\u2032 (kPa)", 13.0f, 3);
  // Wider text measures wider: 20 characters against 10 of the same.
  EXPECT_NEAR(font.measure("mmmmmmmmmmmmmmmmmmmm", 16.0f).width, 2.0f * font.measure("mmmmmmmmmm", 16.0f).width, 2.0f);
}

TEST(Canvas, MissingFontFallsBackToTheBitmapFont) {
  Font font("/nonexistent/font.ttf");
  EXPECT_FALSE(font.trueType());
  // 32 pixels: the 8x16 glyphs doubled.
  EXPECT_EQ(font.measure("abc", 32.0f).width, 3 * 16);
  EXPECT_EQ(font.lineHeight(32.0f), 32.0f);
  expectTextInItsBox(font, "Hg 5 mm", 32.0f, 4);
}

TEST(Canvas, LinesCoverTheirEndpointsAndTheirWidth) {
  Font font;
  Image img = blank(64, 48);
  Canvas c(img, font);
  c.line(10.5f, 10.5f, 50.5f, 30.5f, 3.0f, kWhite);
  EXPECT_EQ(img.pixel(10, 10)[0], 255);
  EXPECT_EQ(img.pixel(50, 30)[0], 255);
  EXPECT_FALSE(lit(img, 10, 30));
  EXPECT_FALSE(lit(img, 50, 10));
  // A horizontal line 3 pixels wide through row centres 20.5: rows 19..21 full, 17 and 23 empty.
  Image h = blank(64, 48);
  Canvas ch(h, font);
  ch.line(5.5f, 20.5f, 55.5f, 20.5f, 3.0f, kWhite);
  for (int y : {19, 20, 21}) EXPECT_EQ(h.pixel(30, y)[0], 255) << y;
  EXPECT_FALSE(lit(h, 30, 17));
  EXPECT_FALSE(lit(h, 30, 23));
}

TEST(Canvas, TranslucentPolylineBlendsOnceAtItsJoints) {
  Font font;
  Image img = blank(64, 48);
  Canvas c(img, font);
  const float xy[] = {5.5f, 20.5f, 30.5f, 20.5f, 55.5f, 20.5f};
  c.polyline(xy, 3, 3.0f, {1.0f, 1.0f, 1.0f, 0.5f});
  EXPECT_EQ(img.pixel(30, 20)[0], img.pixel(15, 20)[0]);
  EXPECT_NEAR(img.pixel(15, 20)[0], 128, 1);
}

TEST(Canvas, ClipKeepsDrawingInside) {
  Font font;
  Image img = blank(64, 48);
  Canvas c(img, font);
  c.setClip({10.0f, 10.0f, 20.0f, 20.0f});
  c.fillRect({0.0f, 0.0f, 64.0f, 48.0f}, kWhite);
  c.line(0.0f, 0.0f, 64.0f, 48.0f, 5.0f, kWhite);
  const Ink k = ink(img);
  EXPECT_EQ(k.x0, 10);
  EXPECT_EQ(k.y0, 10);
  EXPECT_EQ(k.x1, 30);
  EXPECT_EQ(k.y1, 30);
}

TEST(Canvas, WrappingNeverBreaksANoBreakSpace) {
  Font font;
  const std::string number = "r_u\u00a0=\u00a00.93";
  const std::string text = "loading: undrained cyclic shear \u00b7 " + number + " \u00b7 pore pressure rising";
  for (float w : {40.0f, 90.0f, 150.0f, 300.0f}) {
    const std::vector<std::string> lines = wrapText(font, text, 14.0f, w);
    int holding = 0;
    for (const std::string& l : lines) holding += l.find(number) != std::string::npos;
    EXPECT_EQ(holding, 1) << w;
    // A line holding more than one word fits the width.
    for (const std::string& l : lines) {
      if (l.find(' ') != std::string::npos) {
        EXPECT_LE(font.measure(l, 14.0f).width, w) << l;
      }
    }
  }
}

TEST(Chart, CurvesAndLabelsStayInTheirRect) {
  Font font;
  Image img = blank(400, 300);
  Canvas c(img, font);
  std::vector<double> t, u;
  for (int i = 0; i <= 100; ++i) {
    t.push_back(0.01 * i);
    u.push_back(1e3 * std::sin(0.2 * i));
  }
  const Color blue = {0.2f, 0.5f, 1.0f, 1.0f};
  ChartSpec spec;
  spec.title = "(c) excess pore pressure";
  spec.x_label = "t (s)";
  spec.y_label = "u (kPa)";
  spec.y_scale = 1e-3;
  std::vector<float> points;
  const PixelRect rect = {50.0f, 40.0f, 300.0f, 220.0f};
  drawChart(c, rect, spec, {{"cell (3,3,2)", blue, &t, &u}}, ChartStyle{}, points);
  const Ink k = ink(img);
  ASSERT_GT(k.count, 0);
  EXPECT_GE(k.x0, rect.x);
  EXPECT_GE(k.y0, rect.y);
  EXPECT_LE(k.x1, rect.right());
  EXPECT_LE(k.y1, rect.bottom());
  // The curve's colour is drawn (blue dominant pixels), and not only in the legend's row.
  int curve = 0;
  for (int y = static_cast<int>(rect.y + 45); y < rect.bottom() - 30; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      curve += p[2] > 200 && p[0] < 100;
    }
  }
  EXPECT_GT(curve, 100);
}

}  // namespace
}  // namespace qs::render
