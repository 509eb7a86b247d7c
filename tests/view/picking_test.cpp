// Picking through the camera: the ray through a pixel, the nearest sphere on it, the cell it
// enters or crosses on a slice of the pore-water grid.
#include "app/view/picking.h"

#include <gtest/gtest.h>

#include "render/camera.h"

namespace qs::app {
namespace {

// A camera from render/camera.h looking at a known point: the ray through the view's centre
// passes through the target, and one through a corner does not.
TEST(Picking, CentreRayHitsTheSphereAtTheTarget) {
  render::Camera cam = render::frameBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(0.02f, 0.02f, 0.02f),
                                        render::ViewPreset::kIso, 1.5f);
  const int w = 900, h = 600;
  const Eigen::Matrix4f vp = render::perspectiveMatrix(cam.fov_y, 1.5f, 0.001f, 10.0f) *
                             render::viewMatrix(cam);
  const Eigen::Matrix4d inv = vp.cast<double>().inverse();
  const core::Vec3 target = cam.target.cast<double>();
  const std::vector<core::Vec3> centre = {target + core::Vec3(0.05, 0.05, 0.05), target};
  const std::vector<double> radius = {0.001, 0.001};
  const Ray ray = screenRay(inv, 0.5 * w, 0.5 * h, w, h);
  // The ray passes through the target (distance from the target to the line ~ 0).
  const core::Vec3 oc = target - ray.origin;
  EXPECT_LT((oc - oc.dot(ray.dir) * ray.dir).norm(), 1e-6);
  const auto hit = pickSphere(ray, centre, radius);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->index, 1u);
  EXPECT_NEAR(hit->t, oc.norm() - 0.001, 1e-6);
  EXPECT_FALSE(pickSphere(screenRay(inv, 5.0, 5.0, w, h), centre, radius).has_value());
}

TEST(Picking, NearestOfTwoSpheresOnTheRay) {
  const Ray ray{core::Vec3(0, 0, 10), core::Vec3(0, 0, -1)};
  const std::vector<core::Vec3> centre = {core::Vec3(0, 0, 0), core::Vec3(0, 0, 5),
                                          core::Vec3(3, 0, 8)};
  const std::vector<double> radius = {1.0, 1.0, 1.0};
  const auto hit = pickSphere(ray, centre, radius);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->index, 1u);
  EXPECT_DOUBLE_EQ(hit->t, 4.0);
}

TEST(Picking, ScreenPointToCell) {
  core::CellGrid grid;
  grid.origin = core::Vec3(0, 0, 0);
  grid.width = core::Vec3(1, 1, 1);
  grid.n = core::Vec3i(4, 3, 2);
  // Looking down -z onto the top face at (2.5, 1.5): enters cell (2, 1, top layer 1).
  const Ray down{core::Vec3(2.5, 1.5, 10), core::Vec3(0, 0, -1)};
  auto c = pickCell(down, grid);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, core::Vec3i(2, 1, 1));
  // The slice z = 0.5 under the same point is the bottom layer.
  c = pickSliceCell(down, grid, 2, 0.5);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, core::Vec3i(2, 1, 0));
  // Missing the grid.
  EXPECT_FALSE(pickCell(Ray{core::Vec3(9, 9, 10), core::Vec3(0, 0, -1)}, grid).has_value());
  // Along +x from outside: the first cell entered is x = 0.
  c = pickCell(Ray{core::Vec3(-5, 0.2, 1.7), core::Vec3(1, 0, 0)}, grid);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, core::Vec3i(0, 0, 1));
  EXPECT_EQ(*cellAt(grid, core::Vec3(3.999, 2.999, 1.999)), core::Vec3i(3, 2, 1));
  EXPECT_FALSE(cellAt(grid, core::Vec3(5, 0, 0)).has_value());
}

// Through a real camera: the pixel where a cell centre projects picks that cell on a slice.
TEST(Picking, ProjectedCellCentrePicksItsCell) {
  core::CellGrid grid;
  grid.origin = core::Vec3(0, 0, 0);
  grid.width = core::Vec3(0.004, 0.004, 0.004);
  grid.n = core::Vec3i(6, 6, 6);
  const render::Camera cam = render::frameBox(Eigen::Vector3f(0, 0, 0),
                                              Eigen::Vector3f(0.024f, 0.024f, 0.024f),
                                              render::ViewPreset::kY, 1.0f);
  const Eigen::Matrix4f vp = render::perspectiveMatrix(cam.fov_y, 1.0f, 0.001f, 10.0f) *
                             render::viewMatrix(cam);
  const int w = 800, h = 800;
  const core::Vec3 centre(0.004 * 4.5, 0.004 * 2.5, 0.004 * 1.5);  // cell (4, 2, 1)
  const Eigen::Vector4f clip = vp * Eigen::Vector4f(centre.x(), centre.y(), centre.z(), 1.0f);
  const double px = (clip.x() / clip.w() + 1.0) * 0.5 * w;
  const double py = (1.0 - clip.y() / clip.w()) * 0.5 * h;
  const Ray ray = screenRay(vp.cast<double>().inverse(), px, py, w, h);
  const auto c = pickSliceCell(ray, grid, 1, centre.y());
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, core::Vec3i(4, 2, 1));
}

}  // namespace
}  // namespace qs::app
