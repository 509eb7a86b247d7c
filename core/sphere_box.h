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

// The volumes and the cut-face areas of one split together, sharing their arctangents (the
// disc-segment angles are those of the two-plane corners, and the three-plane corner's lower
// angles are the complements of the other corners' upper ones: at most ten arctangents for three
// planes, three for two, none for one). volume: as sphereSplitVolumes(r, p, split). area[a], for
// every split axis a: as discSplitAreas(sqrt(r^2 - p[a]^2), {p[lo], p[hi]}, {split[lo],
// split[hi]}), lo < hi the other two axes; area[a] of an unsplit axis is zero.
void sphereSplitPieces(double r, const Vec3& p, const std::array<bool, 3>& split,
                       std::array<double, 8>& volume, std::array<std::array<double, 4>, 3>& area);
// The same with the split axes as a mask (bit a).
void sphereSplitPieces(double r, const Vec3& p, int mask, std::array<double, 8>& volume,
                       std::array<std::array<double, 4>, 3>& area);

// max(v, 0) and the larger / smaller of two values, as one instruction where there is SSE2
// (the compiler would otherwise branch, and mispredict on split data). Operands are not NaN.
#if defined(__SSE2__) && (defined(__GNUC__) || defined(__clang__))
typedef double SseDouble2 __attribute__((vector_size(16)));
inline double larger(double a, double b) {
  return __builtin_ia32_maxsd(SseDouble2{a, 0.0}, SseDouble2{b, 0.0})[0];
}
inline double smaller(double a, double b) {
  return __builtin_ia32_minsd(SseDouble2{a, 0.0}, SseDouble2{b, 0.0})[0];
}
#else
inline double larger(double a, double b) { return a > b ? a : b; }
inline double smaller(double a, double b) { return a < b ? a : b; }
#endif
inline double positivePart(double v) { return larger(v, 0.0); }

// fdlibm's atan about a reduction point with atan = hi + lo: atan(c) + atan(u) (s_atan.c's
// polynomial and its high/low split), shared by atan2NonNegative and its SIMD-lane twin.
inline double atanReduced(double u, double hi, double lo) {
  const double z = u * u, w = z * z;
  const double s1 =
      z * (3.33333333333329318027e-01 +
           w * (1.42857142725034663711e-01 +
                w * (9.09088713343650656196e-02 +
                     w * (6.66107313738753120669e-02 +
                          w * (4.97687799461593236017e-02 + w * 1.62858201153657823623e-02)))));
  const double s2 =
      w * (-1.99999999998764832476e-01 +
           w * (-1.11111104054623557880e-01 +
                w * (-7.69187620504482999495e-02 +
                     w * (-5.83357013379057348645e-02 + w * -3.65315727442169155270e-02))));
  return hi - ((u * (s1 + s2) - lo) - u);
}

// atan2(y, x) for y, x >= 0 (0 for y = x = 0), within 1 ulp of std::atan2, without branches
// (so that a batch of splits runs at full speed). fdlibm's s_atan.c: its reduction intervals,
// coefficients and high/low constants, with one division: t = min/max in [0, 1] and
// u = (t - c)/(1 + c t) = (min - c max)/(max + c min), c in {0, 1/2, 1} by the interval of t (the
// numerator is exact by Sterbenz's lemma); pi/2 - atan(t) where y > x.
inline double atan2NonNegative(double y, double x) {
  static constexpr double kHi[3] = {0.0, 4.63647609000806093515e-01, 7.85398163397448278999e-01};
  static constexpr double kLo[3] = {0.0, 2.26987774529616870924e-17, 3.06161699786838301793e-17};
  static constexpr double kC[3] = {0.0, 0.5, 1.0};
  static constexpr double kBase[2] = {0.0, 1.57079632679489655800e+00};
  static constexpr double kBaseLo[2] = {0.0, 6.12323399573676603587e-17};
  static constexpr double kSign[2] = {1.0, -1.0};
  const double num = smaller(y, x), den = larger(y, x);
  const int swap = y > x ? 1 : 0;
  const int id = ((num >= 0.4375 * den ? 1 : 0) + (num >= 0.6875 * den ? 1 : 0)) &
                 -(den > 0.0 ? 1 : 0);
  const double c = kC[id];
  const double u = (num - c * den) / larger(den + c * num, 4.9406564584124654e-324);  // 0/0: 0
  const double a = atanReduced(u, kHi[id], kLo[id]);
  return kBase[swap] + kSign[swap] * (a - kBaseLo[swap]);
}

// Volume of the spherical cap { |p| <= r, x >= a } for -r <= a <= r: pi (r-a)^2 (2r+a) / 3.
double sphereCapVolume(double r, double a);

}  // namespace qs::core
