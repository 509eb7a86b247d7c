#include "app/view/picking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qs::app {

Ray screenRay(const Eigen::Matrix4d& inverse_view_projection, double px, double py, int width,
              int height) {
  // Pixel centre to normalised device coordinates (y up), then unproject the near and far
  // points of that pixel; the ray runs from the near one towards the far one.
  const double nx = 2.0 * px / width - 1.0;
  const double ny = 1.0 - 2.0 * py / height;
  const Eigen::Vector4d near_h = inverse_view_projection * Eigen::Vector4d(nx, ny, -1.0, 1.0);
  const Eigen::Vector4d far_h = inverse_view_projection * Eigen::Vector4d(nx, ny, 1.0, 1.0);
  const core::Vec3 near_p = near_h.head<3>() / near_h.w();
  const core::Vec3 far_p = far_h.head<3>() / far_h.w();
  return Ray{near_p, (far_p - near_p).normalized()};
}

std::optional<SphereHit> pickSphere(const Ray& ray, const std::vector<core::Vec3>& centre,
                                    const std::vector<double>& radius) {
  // |o + t d - c|^2 = r^2 with |d| = 1:  t^2 + 2 b t + c0 = 0, b = d.(o - c),
  // c0 = |o - c|^2 - r^2; the entry point is t = -b - sqrt(b^2 - c0) (or the exit point when the
  // origin is inside the sphere).
  std::optional<SphereHit> best;
  const std::size_t n = std::min(centre.size(), radius.size());
  for (std::size_t i = 0; i < n; ++i) {
    const core::Vec3 oc = ray.origin - centre[i];
    const double b = ray.dir.dot(oc);
    const double c0 = oc.squaredNorm() - radius[i] * radius[i];
    const double disc = b * b - c0;
    if (disc < 0.0) continue;
    const double s = std::sqrt(disc);
    double t = -b - s;
    if (t < 0.0) t = -b + s;
    if (t < 0.0) continue;
    if (!best || t < best->t) best = SphereHit{i, t};
  }
  return best;
}

std::optional<core::Vec3i> cellAt(const core::CellGrid& grid, const core::Vec3& p) {
  core::Vec3i c;
  for (int a = 0; a < 3; ++a) {
    if (grid.n[a] <= 0) return std::nullopt;
    const double f = (p[a] - grid.origin[a]) / grid.width[a];
    if (f < -1e-9 || f > grid.n[a] + 1e-9) return std::nullopt;
    c[a] = std::clamp(static_cast<int>(std::floor(f)), 0, grid.n[a] - 1);
  }
  return c;
}

std::optional<core::Vec3i> pickCell(const Ray& ray, const core::CellGrid& grid) {
  // Slab method against the grid's box: the entry parameter is the largest of the per-axis
  // entries, the exit the smallest of the exits.
  double t_in = 0.0;
  double t_out = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double lo = grid.origin[a];
    const double hi = grid.origin[a] + grid.width[a] * grid.n[a];
    if (std::abs(ray.dir[a]) < 1e-300) {
      if (ray.origin[a] < lo || ray.origin[a] > hi) return std::nullopt;
      continue;
    }
    double t0 = (lo - ray.origin[a]) / ray.dir[a];
    double t1 = (hi - ray.origin[a]) / ray.dir[a];
    if (t0 > t1) std::swap(t0, t1);
    t_in = std::max(t_in, t0);
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out) return std::nullopt;
  // A hair inside, so the point falls in the entered cell and not on its face.
  const double t = t_in + 1e-9 * std::max(1.0, t_out - t_in);
  return cellAt(grid, ray.origin + t * ray.dir);
}

std::optional<core::Vec3i> pickSliceCell(const Ray& ray, const core::CellGrid& grid, int axis,
                                         double position) {
  if (std::abs(ray.dir[axis]) < 1e-300) return std::nullopt;
  const double t = (position - ray.origin[axis]) / ray.dir[axis];
  if (t < 0.0) return std::nullopt;
  core::Vec3 p = ray.origin + t * ray.dir;
  p[axis] = position;
  return cellAt(grid, p);
}

}  // namespace qs::app
