// Camera maths: presets look where they say, framing holds the whole box, orbit/pan/zoom.
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"

namespace qs::render {
namespace {

TEST(Camera, PresetsLookAlongTheirAxis) {
  const Eigen::Vector3f lo(0, 0, 0), hi(0.1f, 0.05f, 0.08f);
  struct Case {
    ViewPreset view;
    Eigen::Vector3f look;  // direction from the eye to the target
  };
  for (const Case& c : {Case{ViewPreset::kX, {1, 0, 0}}, Case{ViewPreset::kY, {0, 1, 0}},
                        Case{ViewPreset::kZ, {0, 0, -1}}}) {
    const Camera cam = frameBox(lo, hi, c.view, 16.0f / 9.0f);
    const Eigen::Vector3f d = (cam.target - eyePosition(cam)).normalized();
    EXPECT_NEAR(d.dot(c.look), 1.0f, 1e-5f) << viewPresetName(c.view);
  }
  // Along y, +x is to the right on screen and +z up.
  const Camera cy = frameBox(lo, hi, ViewPreset::kY, 1.0f);
  const Eigen::Vector3f a = projectToPixel(cy, cy.target, 100, 100);
  const Eigen::Vector3f b = projectToPixel(cy, cy.target + Eigen::Vector3f(0.01f, 0, 0), 100, 100);
  const Eigen::Vector3f c = projectToPixel(cy, cy.target + Eigen::Vector3f(0, 0, 0.01f), 100, 100);
  EXPECT_GT(b.x(), a.x() + 1.0f);
  EXPECT_LT(c.y(), a.y() - 1.0f);  // pixel y grows downwards
  // From above (z), +y is up on screen.
  const Camera cz = frameBox(lo, hi, ViewPreset::kZ, 1.0f);
  const Eigen::Vector3f d = projectToPixel(cz, cz.target + Eigen::Vector3f(0, 0.01f, 0), 100, 100);
  EXPECT_LT(d.y(), projectToPixel(cz, cz.target, 100, 100).y() - 1.0f);
}

TEST(Camera, FramingHoldsEveryCornerWithItsMargin) {
  const Eigen::Vector3f lo(-0.2f, 0.0f, 0.1f), hi(0.3f, 0.1f, 0.5f);
  const int w = 1280, h = 720;
  for (ViewPreset view : {ViewPreset::kIso, ViewPreset::kX, ViewPreset::kY, ViewPreset::kZ}) {
    const Camera cam = frameBox(lo, hi, view, static_cast<float>(w) / h, 0.1f);
    float xmin = 1e9f, xmax = -1e9f, ymin = 1e9f, ymax = -1e9f;
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3f p((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                              (k & 4) ? hi.z() : lo.z());
      const Eigen::Vector3f q = projectToPixel(cam, p, w, h);
      EXPECT_GT(q.z(), 0.0f);
      xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
      ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
    }
    SCOPED_TRACE(viewPresetName(view));
    EXPECT_GE(xmin, 0.1f * w - 1.0f);
    EXPECT_LE(xmax, 0.9f * w + 1.0f);
    EXPECT_GE(ymin, 0.1f * h - 1.0f);
    EXPECT_LE(ymax, 0.9f * h + 1.0f);
    // Tight: some corner touches the margin on one axis.
    const bool tight = xmin < 0.1f * w + 2 || xmax > 0.9f * w - 2 || ymin < 0.1f * h + 2 ||
                       ymax > 0.9f * h - 2;
    EXPECT_TRUE(tight);
  }
}

TEST(Camera, OrbitPanZoom) {
  Camera c;
  c.distance = 2.0f;
  orbit(c, 0.0f, 10.0f);
  EXPECT_NEAR(c.pitch, 1.5707963f, 1e-6f);  // clamped at straight down
  zoom(c, 0.5f);
  EXPECT_FLOAT_EQ(c.distance, 1.0f);
  c.pitch = 0.0f;
  c.yaw = -1.5707963f;  // looking along +y, right = +x
  const Eigen::Vector3f t0 = c.target;
  pan(c, 0.5f, 0.0f);  // drag right by half the view height: the scene follows, target moves -x
  EXPECT_LT(c.target.x(), t0.x());
  EXPECT_NEAR(c.target.x(), -0.5f * 2.0f * std::tan(0.3f), 1e-5f);
  const Eigen::Vector3f e = eyePosition(c);
  EXPECT_NEAR((e - c.target).norm(), 1.0f, 1e-5f);
}

}  // namespace
}  // namespace qs::render
