// Picking an element or a cell from a screen point through the camera: the ray through a pixel,
// the nearest sphere it enters, the cell it enters (or crosses on a slice), on the pore-water
// grid itself (core::CellGrid).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <vector>

#include "core/pore_model.h"
#include "core/vec.h"

namespace qs::app {

struct Ray {
  core::Vec3 origin;
  core::Vec3 dir;  // unit
};

// The ray through pixel (px, py) of a viewport of width x height pixels (origin top left, y
// down, as window systems report the mouse), from the inverse of projection * view.
Ray screenRay(const Eigen::Matrix4d& inverse_view_projection, double px, double py, int width,
              int height);

// Nearest sphere the ray enters: index and distance along the ray; none if it misses them all.
struct SphereHit {
  std::size_t index = 0;
  double t = 0.0;  // m along the ray
};
std::optional<SphereHit> pickSphere(const Ray& ray, const std::vector<core::Vec3>& centre,
                                    const std::vector<double>& radius);

// The cell holding point p (onto the grid within round-off); none if p lies outside it (unlike
// core::CellGrid::cellOf, which clamps every point onto the grid).
std::optional<core::Vec3i> cellAt(const core::CellGrid& grid, const core::Vec3& p);
// The first cell the ray enters (where it crosses into the grid's box); none if it misses.
std::optional<core::Vec3i> pickCell(const Ray& ray, const core::CellGrid& grid);
// The cell where the ray crosses the plane x[axis] = position (a slice); none if it misses.
std::optional<core::Vec3i> pickSliceCell(const Ray& ray, const core::CellGrid& grid, int axis,
                                         double position);

}  // namespace qs::app
