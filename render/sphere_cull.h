// Conservative occlusion culling of spheres on the CPU, so that the GPU (llvmpipe: a CPU too)
// shades only spheres that may show. In a packed bed seen from outside most spheres are hidden
// behind the surface layer, and an impostor that writes gl_FragDepth gets no early depth test,
// so every hidden sphere would cost its full quad of fragment work.
//
// Two passes over a coarse tile grid (kCullTile pixels square), order independent:
//  1. occluders: the disc of radius r in the plane z = z_c through a sphere's centre, normal to
//     the view axis, lies inside the sphere, so the sphere covers its projection (a circle of
//     radius f r / z_c) at a view depth <= z_c. Each tile wholly inside the square inscribed in
//     that circle keeps the least such z_c.
//  2. a sphere is hidden when every tile its exact screen footprint touches is covered nearer
//     than the sphere's nearest point, z_c - r; spheres wholly outside the view are dropped too.
// The image is the same with and without culling (tests/render checks this pixel for pixel).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "render/scene.h"

namespace qs::render {

inline constexpr int kCullTile = 1;  // pixels: coarser tiles lose the rims between discs

// Sorts the spheres of a view of width x height pixels (view matrix, vertical focal factor
// f = 1 / tan(fov_y / 2), aspect w / h, near-plane distance in m) into those drawn as point
// sprites (footprint inside the view and at most max_point pixels wide: one vertex each) and
// those drawn as quads (the rest), dropping hidden ones when `occlusion` is set and those wholly
// outside the view always. Indices ascend; `tiles` is scratch.
void classifySpheres(const SphereSet& spheres, const Eigen::Matrix4f& view, float f, float aspect,
                     int width, int height, float near, bool occlusion, float max_point,
                     std::vector<std::uint32_t>& points, std::vector<std::uint32_t>& quads,
                     std::vector<float>& tiles);

}  // namespace qs::render
