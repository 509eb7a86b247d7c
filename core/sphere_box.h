// Exact volume of a sphere inside an axis-aligned box, for the cell pore volumes (seed point 1:
// "exact element volume is calculated in each cell", improving on a whole sphere per centre cell).
//
// Everything reduces to one closed form, the *corner* volume
//     F(a, b, c) = |{ p : |p| <= r, x >= a, y >= b, z >= c }|,   0 <= a, b, c,
// of a sphere of radius r centred at the origin (derivation in sphere_box.cpp). Reflections give
// any signs (a half-space x >= a with a < 0 is the whole sphere minus the reflected x >= -a), an
// absent plane is two mirror copies of the plane through the centre (F(a,b,-inf) = 2 F(a,b,0)),
// and a box is the inclusion-exclusion of its eight corners.
// Lengths in m, volumes in m^3.
#pragma once

#include <array>

#include "core/vec.h"

namespace qs::core {

// F(a, b, c) above for a, b, c >= 0; zero when the corner point lies outside the sphere.
double sphereCornerVolume(double r, double a, double b, double c);

// |{ |p| <= r, x >= a, y >= b, z >= c }| for any a, b, c, each possibly -infinity (no plane).
double sphereOrthantVolume(double r, double a, double b, double c);

// Volume of the sphere (centre, r) inside the box [lo, hi] (any box; zero if they miss).
double sphereBoxVolume(const Vec3& centre, double r, const Vec3& lo, const Vec3& hi);

// The pieces of a sphere cut by up to three axis-aligned planes, one per axis, at offsets
// p[a] = plane - centre (|p[a]| < r where split[a]; ignored otherwise). piece[m] is the part with,
// for every split axis a, bit a of m set on the + side (x_a >= plane) and clear on the - side;
// on unsplit axes only bit 0 appears, so at most 2^(split axes) entries are non-zero. The pieces
// sum to 4/3 pi r^3 up to round-off. Costs at most four corner volumes (all planes cut).
std::array<double, 8> sphereSplitVolumes(double r, const Vec3& p, const std::array<bool, 3>& split);

// The 2-D analogue for the cross-section of the sphere by a plane: a disc of radius rho, cut by
// up to two lines at offsets p[0], p[1] (relative to its centre) along its two in-plane axes.
// area[m] has bit k set on the + side of line k; at most 2^(split lines) non-zero entries.
std::array<double, 4> discSplitAreas(double rho, const std::array<double, 2>& p,
                                     const std::array<bool, 2>& split);

// Volume of the spherical cap { |p| <= r, x >= a } for -r <= a <= r: pi (r-a)^2 (2r+a) / 3.
double sphereCapVolume(double r, double a);

}  // namespace qs::core
