// OSMesa image checks of the renderer: a known scene renders, the pixel over a sphere's centre
// has its map colour, the background is the background colour, nearer spheres hide farther ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "app/headless/osmesa_context.h"
#include "bench/render_bench.h"
#include "render/colormap.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace qs::render {
namespace {

constexpr int kW = 160;
constexpr int kH = 120;
constexpr int kTolerance = 3;  // 8-bit levels: rounding plus the headlight's cos of a sub-pixel

int byte(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

void expectPixel(const Image& im, int x, int y, const Color& c, int tol = kTolerance) {
  const std::uint8_t* p = im.pixel(x, y);
  EXPECT_NEAR(p[0], byte(c.r), tol) << "at " << x << "," << y;
  EXPECT_NEAR(p[1], byte(c.g), tol) << "at " << x << "," << y;
  EXPECT_NEAR(p[2], byte(c.b), tol) << "at " << x << "," << y;
}

// A scene with no overlay, looking along +y at the origin from 1 m.
Scene bareScene() {
  Scene s;
  s.background = {0.2f, 0.4f, 0.6f, 1.0f};
  s.overlay.show_time = false;
  s.camera.target = Eigen::Vector3f::Zero();
  s.camera.yaw = -1.5707963f;
  s.camera.pitch = 0.0f;
  s.camera.distance = 1.0f;
  return s;
}

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    context = std::make_unique<app::OsMesaContext>(kW, kH);
    renderer = std::make_unique<Renderer>(*context);
  }
  Image draw(const Scene& scene) {
    renderer->render(scene);
    context->endFrame();
    Image im;
    renderer->readPixels(im);
    return im;
  }
  std::unique_ptr<app::OsMesaContext> context;
  std::unique_ptr<Renderer> renderer;
};

TEST_F(RendererTest, KnownSphereShowsItsMapColourOverBackground) {
  Scene s = bareScene();
  s.spheres.centre = {Eigen::Vector3f(0.0f, 0.0f, 0.0f)};
  s.spheres.radius = {0.2f};
  s.spheres.mode = ColorMode::kScalar;
  s.spheres.scalar = {3.0f};
  s.spheres.scale = {ColorMap::kViridis, 1.0, 5.0};  // 3 is mid-range
  const Image im = draw(s);
  ASSERT_EQ(im.width, kW);
  ASSERT_EQ(im.height, kH);

  const Eigen::Vector3f c = projectToPixel(s.camera, s.spheres.centre[0], kW, kH);
  const Color expected = mapColor(ColorMap::kViridis, 0.5);
  expectPixel(im, static_cast<int>(c.x()), static_cast<int>(c.y()), expected);
  expectPixel(im, 0, 0, s.background, 0);
  expectPixel(im, kW - 1, kH - 1, s.background, 0);

  // Not blank: the sphere covers about pi (0.2 / tan(0.3))^2 / (2 / tan 0.3 ... ) of the view;
  // just ask for a sizeable number of non-background pixels.
  int lit = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = im.pixel(x, y);
      if (std::abs(p[0] - byte(s.background.r)) + std::abs(p[1] - byte(s.background.g)) +
              std::abs(p[2] - byte(s.background.b)) > 6)
        ++lit;
    }
  EXPECT_GT(lit, 1000);
  EXPECT_LT(lit, kW * kH);
}

TEST_F(RendererTest, SingleAndPerItemColours) {
  Scene s = bareScene();
  s.spheres.centre = {Eigen::Vector3f(-0.15f, 0.0f, 0.0f), Eigen::Vector3f(0.15f, 0.0f, 0.0f)};
  s.spheres.radius = {0.1f, 0.1f};
  s.spheres.mode = ColorMode::kRgb;
  s.spheres.rgb = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}};
  Image im = draw(s);
  for (int i = 0; i < 2; ++i) {
    const Eigen::Vector3f c = projectToPixel(s.camera, s.spheres.centre[i], kW, kH);
    expectPixel(im, static_cast<int>(c.x()), static_cast<int>(c.y()), s.spheres.rgb[i]);
  }
  s.spheres.mode = ColorMode::kSingle;
  s.spheres.single = {0.9f, 0.8f, 0.1f, 1.0f};
  im = draw(s);
  const Eigen::Vector3f c = projectToPixel(s.camera, s.spheres.centre[1], kW, kH);
  expectPixel(im, static_cast<int>(c.x()), static_cast<int>(c.y()), s.spheres.single);
}

TEST_F(RendererTest, NearerSphereHidesFartherWhateverTheOrder) {
  // Red in front (eye on -y), blue behind and a little to the right; their discs overlap at the
  // blue one's centre, which must show red whichever is drawn first.
  const Eigen::Vector3f near_c(0.0f, -0.15f, 0.0f), far_c(0.12f, 0.15f, 0.0f);
  const Color red = {1.0f, 0.0f, 0.0f, 1.0f}, blue = {0.0f, 0.0f, 1.0f, 1.0f};
  for (int order = 0; order < 2; ++order) {
    Scene s = bareScene();
    s.spheres.mode = ColorMode::kRgb;
    if (order == 0) {
      s.spheres.centre = {near_c, far_c};
      s.spheres.rgb = {red, blue};
    } else {
      s.spheres.centre = {far_c, near_c};
      s.spheres.rgb = {blue, red};
    }
    s.spheres.radius = {0.12f, 0.12f};
    const Image im = draw(s);
    const Eigen::Vector3f p = projectToPixel(s.camera, far_c, kW, kH);
    const std::uint8_t* px = im.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
    EXPECT_GT(px[0], 100) << "order " << order;
    EXPECT_LT(px[2], 20) << "order " << order;
    // The far sphere's right edge, clear of the near one, is blue.
    const Eigen::Vector3f q =
        projectToPixel(s.camera, far_c + Eigen::Vector3f(0.1f, 0.0f, 0.0f), kW, kH);
    const std::uint8_t* qx = im.pixel(static_cast<int>(q.x()), static_cast<int>(q.y()));
    EXPECT_GT(qx[2], 40) << "order " << order;
    EXPECT_LT(qx[0], 20) << "order " << order;
  }
}

TEST_F(RendererTest, SpheresIntersectWithCorrectDepth) {
  // Two equal spheres at the same depth overlapping: at the midpoint between their centres the
  // visible surface belongs to neither in particular, but a sphere pushed 0.05 m nearer wins
  // there: depth comes from the ray hit, not from the quad.
  Scene s = bareScene();
  s.spheres.mode = ColorMode::kRgb;
  s.spheres.centre = {Eigen::Vector3f(-0.05f, -0.05f, 0.0f), Eigen::Vector3f(0.05f, 0.0f, 0.0f)};
  s.spheres.radius = {0.1f, 0.1f};
  s.spheres.rgb = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 1.0f}};
  const Image im = draw(s);
  const Eigen::Vector3f p =
      projectToPixel(s.camera, Eigen::Vector3f(0.03f, 0.0f, 0.0f), kW, kH);
  const std::uint8_t* px = im.pixel(static_cast<int>(p.x()), static_cast<int>(p.y()));
  EXPECT_GT(px[0], 60);  // red: its surface is nearer there than blue's
  EXPECT_LT(px[2], 20);
}

TEST_F(RendererTest, SliceAndOverlayDraw) {
  Scene s = bareScene();
  s.cells.origin = Eigen::Vector3f(-0.3f, -0.1f, -0.2f);
  s.cells.width = Eigen::Vector3f(0.2f, 0.2f, 0.2f);
  s.cells.n = Eigen::Vector3i(3, 1, 2);
  s.cells.value = {0, 1, 2, 3, 4, 5};
  s.cells.scale = {ColorMap::kGray, 0.0, 5.0};
  s.cells.view = CellView::kSlice;
  s.cells.slice_axis = 1;
  s.cells.slice_position = 0.0f;
  s.cells.alpha = 1.0f;
  const Image im = draw(s);
  // Cell (i=2, k=1) is index 5: white; cell (0, 0) is black.
  const Eigen::Vector3f w = projectToPixel(s.camera, Eigen::Vector3f(0.2f, 0.0f, 0.1f), kW, kH);
  expectPixel(im, static_cast<int>(w.x()), static_cast<int>(w.y()), {1, 1, 1, 1});
  const Eigen::Vector3f b =
      projectToPixel(s.camera, Eigen::Vector3f(-0.2f, 0.0f, -0.1f), kW, kH);
  expectPixel(im, static_cast<int>(b.x()), static_cast<int>(b.y()), {0, 0, 0, 1});

  // The overlay draws on top: a colour bar changes pixels at the right edge.
  s.overlay.bar.visible = true;
  s.overlay.bar.name = "p";
  s.overlay.bar.unit = "Pa";
  s.overlay.bar.scale = {ColorMap::kViridis, 0.0, 1.0};
  s.cells.view = CellView::kHidden;
  const Image with_bar = draw(s);
  int changed = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = kW / 2; x < kW; ++x)
      if (with_bar.pixel(x, y)[0] != byte(s.background.r)) ++changed;
  EXPECT_GT(changed, 200);

  // A clipped upper end adds a triangle above the bar: pixels change there and nowhere else.
  s.overlay.bar.above = true;
  const Image clipped = draw(s);
  int above_changed = 0, total_changed = 0;
  int first_row = kH;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (clipped.pixel(x, y)[0] != with_bar.pixel(x, y)[0]) {
        ++total_changed;
        first_row = std::min(first_row, y);
      }
  for (int y = 0; y < first_row + 40 && y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      if (clipped.pixel(x, y)[0] != with_bar.pixel(x, y)[0]) ++above_changed;
  EXPECT_GT(total_changed, 20);
  EXPECT_EQ(above_changed, total_changed);
}

TEST_F(RendererTest, OcclusionCullingLeavesTheImageUnchanged) {
  // A packed block seen from the isometric preset: most spheres are hidden and culled, and the
  // picture is the same pixel for pixel.
  Scene s = app::makeBenchScene(4000, kW, kH);
  s.overlay = Overlay{};
  s.overlay.show_time = false;
  renderer->setOcclusionCulling(false);
  const Image all = draw(s);
  EXPECT_EQ(renderer->spheresDrawn(), 4000u);
  renderer->setOcclusionCulling(true);
  const Image culled = draw(s);
  EXPECT_LT(renderer->spheresDrawn(), 3000u);
  ASSERT_EQ(all.rgb.size(), culled.rgb.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < all.rgb.size(); ++i) differ += all.rgb[i] != culled.rgb[i];
  EXPECT_EQ(differ, 0u);
}

TEST_F(RendererTest, SphereAcrossTheViewEdgeAndCloseUp) {
  // A sphere whose centre is outside the view (drawn as a quad, not a point) still shows its
  // visible part; a sphere filling the view (wider than the largest point) shows its centre.
  Scene s = bareScene();
  s.spheres.mode = ColorMode::kSingle;
  s.spheres.single = {0.1f, 0.9f, 0.3f, 1.0f};
  const float half_w = std::tan(0.3f) * 1.0f * kW / kH;  // half view width at the target
  s.spheres.centre = {Eigen::Vector3f(half_w + 0.02f, 0.0f, 0.0f)};
  s.spheres.radius = {0.1f};
  Image im = draw(s);
  const std::uint8_t* p = im.pixel(kW - 2, kH / 2);
  EXPECT_GT(p[1], 80);
  EXPECT_LT(p[0], 60);

  s.spheres.centre = {Eigen::Vector3f(0.0f, 0.0f, 0.0f)};
  s.spheres.radius = {0.5f};
  im = draw(s);
  expectPixel(im, kW / 2, kH / 2, s.spheres.single);
}

}  // namespace
}  // namespace qs::render
