#include "render/sphere_cull.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qs::render {

namespace {

// Screen extent along one axis (NDC) of a sphere with view coordinates (x, z > 0) along that
// axis: the two tangent directions at angles theta +- alpha, theta = atan(x / z),
// alpha = asin(r / sqrt(x^2 + z^2)). False if the footprint reaches past 90 degrees.
bool tangentExtent(float x, float z, float r, float scale, float& lo, float& hi) {
  // tan(theta -+ alpha) = (x w -+ r z) / (z w +- x r) with w = sqrt(d^2 - r^2); the footprint
  // stays within 90 degrees while both denominators are positive.
  const float w2 = x * x + z * z - r * r;
  if (w2 <= 0.0f) return false;
  const float w = std::sqrt(w2);
  const float den_lo = z * w + x * r, den_hi = z * w - x * r;
  if (den_lo <= 1e-6f * z * w || den_hi <= 1e-6f * z * w) return false;
  lo = scale * (x * w - r * z) / den_lo;
  hi = scale * (x * w + r * z) / den_hi;
  return true;
}

}  // namespace

void classifySpheres(const SphereSet& s, const Eigen::Matrix4f& view, float f, float aspect,
                     int width, int height, float near, bool occlusion, float max_point,
                     std::vector<std::uint32_t>& points, std::vector<std::uint32_t>& quads,
                     std::vector<float>& tiles) {
  const std::size_t n = s.size();
  points.clear();
  quads.clear();
  const int tw = (width + kCullTile - 1) / kCullTile;
  const int th = (height + kCullTile - 1) / kCullTile;
  tiles.assign(static_cast<std::size_t>(tw) * th, std::numeric_limits<float>::infinity());
  const float half_w = 0.5f * width, half_h = 0.5f * height;
  const float fx = f / aspect;
  const float inv_tile = 1.0f / kCullTile;

  // View-space centres, reused by both passes: x right, y up, z = distance in front.
  struct V {
    float x, y, z, r;
  };
  std::vector<V> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f& p = s.centre[i];
    const float r = i < s.radius.size() ? s.radius[i] : 0.0f;
    v[i] = {view(0, 0) * p.x() + view(0, 1) * p.y() + view(0, 2) * p.z() + view(0, 3),
            view(1, 0) * p.x() + view(1, 1) * p.y() + view(1, 2) * p.z() + view(1, 3),
            -(view(2, 0) * p.x() + view(2, 1) * p.y() + view(2, 2) * p.z() + view(2, 3)), r};
  }

  // Pass 1: occluders.
  for (const V& q : v) {
    if (!occlusion) break;
    if (q.z - q.r <= near || q.r <= 0.0f) continue;
    const float px = (fx * q.x / q.z) * half_w + half_w;
    const float py = half_h - (f * q.y / q.z) * half_h;  // y down
    const float rho = f * q.r / q.z * half_h;            // pixels (same in x: fx * half_w = f * half_h)
    // Tiles wholly inside the circle, row by row: a row of tiles spanning [ya, yb] is inside
    // over the chord at its edge farther from the centre.
    const int y0 = std::max(0, static_cast<int>(std::floor((py - rho) * inv_tile)));
    const int y1 = std::min(th - 1, static_cast<int>(std::floor((py + rho) * inv_tile)));
    for (int ty = y0; ty <= y1; ++ty) {
      const float ya = ty * static_cast<float>(kCullTile) - py;
      const float yb = ya + kCullTile;
      const float dy = std::max(std::abs(ya), std::abs(yb));
      const float h2 = rho * rho - dy * dy;
      if (h2 <= 0.0f) continue;
      const float hw = std::sqrt(h2);
      const int x0 = std::max(0, static_cast<int>(std::ceil((px - hw) * inv_tile)));
      const int x1 = std::min(tw, static_cast<int>(std::floor((px + hw) * inv_tile)));
      float* row = tiles.data() + static_cast<std::size_t>(ty) * tw;
      for (int tx = x0; tx < x1; ++tx) row[tx] = std::min(row[tx], q.z);
    }
  }

  // Pass 2: keep what may show.
  for (std::size_t i = 0; i < n; ++i) {
    const V& q = v[i];
    if (q.r <= 0.0f) continue;
    if (q.z + q.r <= near) continue;  // wholly behind the near plane
    float ax0, ax1, ay0, ay1;
    if (q.z - q.r <= near || !tangentExtent(q.x, q.z, q.r, fx, ax0, ax1) ||
        !tangentExtent(q.y, q.z, q.r, f, ay0, ay1)) {
      quads.push_back(static_cast<std::uint32_t>(i));  // too near or too wide to judge: keep
      continue;
    }
    // NDC to pixels (y down), then to tiles, with a pixel of slack.
    const float sx0 = ax0 * half_w + half_w - 1.0f, sx1 = ax1 * half_w + half_w + 1.0f;
    const float sy0 = half_h - ay1 * half_h - 1.0f, sy1 = half_h - ay0 * half_h + 1.0f;
    if (sx1 < 0.0f || sy1 < 0.0f || sx0 > width || sy0 > height) continue;  // off screen
    const int x0 = std::max(0, static_cast<int>(std::floor(sx0 * inv_tile)));
    const int x1 = std::min(tw - 1, static_cast<int>(std::floor(sx1 * inv_tile)));
    const int y0 = std::max(0, static_cast<int>(std::floor(sy0 * inv_tile)));
    const int y1 = std::min(th - 1, static_cast<int>(std::floor(sy1 * inv_tile)));
    const float nearest = q.z - q.r;
    bool hidden = occlusion;
    for (int ty = y0; ty <= y1 && hidden; ++ty) {
      const float* row = tiles.data() + static_cast<std::size_t>(ty) * tw;
      for (int tx = x0; tx <= x1; ++tx) {
        if (!(row[tx] < nearest)) {
          hidden = false;
          break;
        }
      }
    }
    if (hidden) continue;
    // A point sprite is clipped with its centre vertex, so only footprints wholly inside the
    // view (with slack) may be points.
    const bool inside = sx0 >= 1.0f && sy0 >= 1.0f && sx1 <= width - 1.0f && sy1 <= height - 1.0f;
    const bool small = std::max(sx1 - sx0, sy1 - sy0) + 4.0f <= max_point;
    (inside && small ? points : quads).push_back(static_cast<std::uint32_t>(i));
  }
}

}  // namespace qs::render
