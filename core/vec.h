// Vector types used throughout the engine. Eigen's fixed 3-vectors (not vectorisable-aligned, so
// they are safe in std::vector without aligned allocators).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace qs::core {

using Vec3 = Eigen::Vector3d;
using Vec3i = Eigen::Vector3i;

}  // namespace qs::core
