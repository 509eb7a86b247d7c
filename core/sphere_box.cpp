// Sphere-box volumes. Derivation of the corner volume F(a, b, c), a, b, c >= 0, sphere radius r
// centred at the origin:
//
// The slice at height z is a disc of radius rho, rho^2 = r^2 - z^2. Its part in the quadrant
// x >= a, y >= b (non-empty while a^2 + b^2 <= rho^2) has the area
//     A(z) = ab - (b/2) sqrt(rho^2 - b^2) - (a/2) sqrt(rho^2 - a^2)
//            + (rho^2/2) (pi/2 - asin(a/rho) - asin(b/rho)),
// (integrate sqrt(rho^2 - x^2) - b over a <= x <= sqrt(rho^2 - b^2)), and
//     F(a, b, c) = integral of A(z) from z = c to z = h, h = sqrt(r^2 - a^2 - b^2).
// Term by term, with s_a^2 = r^2 - a^2, q_a = sqrt(s_a^2 - z^2) (likewise for b), P = r^2 z - z^3/3:
//   integral ab dz                    = ab z,
//   integral sqrt(rho^2 - b^2) dz      = (z q_b + s_b^2 asin(z/s_b)) / 2,
//   integral rho^2 dz                  = P,
//   integral rho^2 asin(a/rho) dz      = I_a, by parts with d/dz asin(a/rho) = a z/(rho^2 q_a):
//     I_a = P asin(a/rho) - integral P a z/((r^2 - z^2) q_a) dz, and since
//     z^2 (r^2 - z^2/3)/(r^2 - z^2) = (z^2 - 2r^2)/3 + (2r^4/3)/(r^2 - z^2),
//     I_a = P asin(a/rho) - a [ (s_a^2/6 - 2r^2/3) asin(z/s_a) - z q_a/6 ]
//           - (2r^3/3) atan(a z / (r q_a)),
//   using integral dz/((r^2 - z^2) q_a) = atan(a z/(r q_a)) / (r a) (r^2 - s_a^2 = a^2).
// So F = G(h) - G(c) with
//   G(z) = ab z - (b/4)(z q_b + s_b^2 asin(z/s_b)) - (a/4)(z q_a + s_a^2 asin(z/s_a))
//          + (pi/4) P - I_a/2 - I_b/2.
// Check: F(0,0,0) = (pi/4)(2r^3/3) = pi r^3/6, one eighth of the sphere.
#include "core/sphere_box.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace qs::core {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kNoPlane = -std::numeric_limits<double>::infinity();

// G(z) of the header comment, given q_a = sqrt(s_a^2 - z^2), q_b = sqrt(s_b^2 - z^2) and the six
// angles it needs (each arcsine taken as atan2 of its legs, accurate where the argument nears 1,
// as it does at the top of the corner): asin(z/s_a) = atan2(z, q_a), asin(a/rho) = atan2(a, q_a),
// and atan(a z/(r q_a)) = atan2(a z, r q_a), likewise for b.
struct CornerAngles {
  double z_a, z_b;    // asin(z/s_a), asin(z/s_b)
  double a_rho, b_rho;  // asin(a/rho), asin(b/rho)
  double t_a, t_b;    // atan(a z/(r q_a)), atan(b z/(r q_b))
};

inline double cornerAntiderivative(double r, double a, double b, double z, double qa, double qb,
                                   const CornerAngles& g) {
  const double r2 = r * r;
  const double sa2 = r2 - a * a;
  const double sb2 = r2 - b * b;
  const double poly = r2 * z - z * z * z / 3.0;
  // I_a and I_b of the header comment.
  const double ia = poly * g.a_rho - a * ((sa2 / 6.0 - 2.0 * r2 / 3.0) * g.z_a - z * qa / 6.0) -
                    (2.0 * r2 * r / 3.0) * g.t_a;
  const double ib = poly * g.b_rho - b * ((sb2 / 6.0 - 2.0 * r2 / 3.0) * g.z_b - z * qb / 6.0) -
                    (2.0 * r2 * r / 3.0) * g.t_b;
  return a * b * z - 0.25 * b * (z * qb + sb2 * g.z_b) - 0.25 * a * (z * qa + sa2 * g.z_a) +
         0.25 * kPi * poly - 0.5 * ia - 0.5 * ib;
}

}  // namespace

double sphereCornerVolume(double r, double a, double b, double c) {
  const double r2 = r * r;
  if (a * a + b * b + c * c >= r2) return 0.0;
  // At the top, z = h, the legs are known exactly: q_a = b, q_b = a, so asin(a/rho) = atan2(a, b)
  // and asin(b/rho) = pi/2 - atan2(a, b): five arctangents instead of six.
  const double h = std::sqrt((r - a) * (r + a) - b * b);
  CornerAngles top;
  top.z_a = std::atan2(h, b);
  top.z_b = std::atan2(h, a);
  top.a_rho = std::atan2(a, b);
  top.b_rho = a == 0.0 && b == 0.0 ? 0.0 : 0.5 * kPi - top.a_rho;  // atan2(0, 0) = 0 for both
  top.t_a = std::atan2(a * h, r * b);
  top.t_b = std::atan2(b * h, r * a);
  double v = cornerAntiderivative(r, a, b, h, b, a, top);
  // G(0) = 0 (every term carries z or an angle that vanishes with it): two-plane corners stop here.
  if (c != 0.0) {
    const double qa = std::sqrt(std::max((r - a) * (r + a) - c * c, 0.0));
    const double qb = std::sqrt(std::max((r - b) * (r + b) - c * c, 0.0));
    CornerAngles low;
    low.z_a = std::atan2(c, qa);
    low.z_b = std::atan2(c, qb);
    low.a_rho = std::atan2(a, qa);
    low.b_rho = std::atan2(b, qb);
    low.t_a = std::atan2(a * c, r * qa);
    low.t_b = std::atan2(b * c, r * qb);
    v -= cornerAntiderivative(r, a, b, c, qa, qb, low);
  }
  return std::max(v, 0.0);
}

double sphereCapVolume(double r, double a) {
  if (a >= r) return 0.0;
  if (a <= -r) return 4.0 / 3.0 * kPi * r * r * r;
  const double d = r - a;
  return kPi * d * d * (2.0 * r + a) / 3.0;
}

double sphereOrthantVolume(double r, double a, double b, double c) {
  std::array<double, 3> v = {a, b, c};
  for (double& x : v) {
    if (x >= r) return 0.0;
    if (x <= -r) x = kNoPlane;
  }
  // A plane below the centre: the sphere without the plane minus the mirrored piece above it.
  for (int k = 0; k < 3; ++k) {
    if (v[k] != kNoPlane && v[k] < 0.0) {
      std::array<double, 3> without = v;
      std::array<double, 3> mirrored = v;
      without[k] = kNoPlane;
      mirrored[k] = -v[k];
      return sphereOrthantVolume(r, without[0], without[1], without[2]) -
             sphereOrthantVolume(r, mirrored[0], mirrored[1], mirrored[2]);
    }
  }
  // Every remaining plane is at or above the centre; an absent one doubles a plane through it.
  double copies = 1.0;
  for (double& x : v) {
    if (x == kNoPlane) {
      copies *= 2.0;
      x = 0.0;
    }
  }
  return copies * sphereCornerVolume(r, v[0], v[1], v[2]);
}

double sphereBoxVolume(const Vec3& centre, double r, const Vec3& lo, const Vec3& hi) {
  // Per axis the slab lo <= x < hi is {x >= lo} minus {x >= hi}; a bound beyond the sphere
  // drops out (upper) or becomes no plane at all (lower).
  std::array<std::array<double, 2>, 3> bound;
  std::array<int, 3> n_terms;
  for (int a = 0; a < 3; ++a) {
    const double l = lo[a] - centre[a];
    const double u = hi[a] - centre[a];
    if (!(u > l) || l >= r || u <= -r) return 0.0;
    bound[a][0] = l <= -r ? kNoPlane : l;
    bound[a][1] = u;
    n_terms[a] = u >= r ? 1 : 2;
  }
  double v = 0.0;
  for (int i = 0; i < n_terms[0]; ++i) {
    for (int j = 0; j < n_terms[1]; ++j) {
      for (int k = 0; k < n_terms[2]; ++k) {
        const double sign = ((i + j + k) & 1) ? -1.0 : 1.0;
        v += sign * sphereOrthantVolume(r, bound[0][i], bound[1][j], bound[2][k]);
      }
    }
  }
  return std::max(v, 0.0);
}

std::array<double, 8> sphereSplitVolumes(double r, const Vec3& p,
                                         const std::array<bool, 3>& split) {
  // Orient every split axis so that its plane lies at q >= 0 above the centre (a reflection,
  // which swaps that axis's + and - sides), then take the volumes U(T) beyond every plane of
  // each subset T of the split axes:
  //   U({}) = sphere, U({a}) = cap, U({a,b}) = 2 F(q_a, q_b, 0), U({a,b,c}) = F(q_a, q_b, q_c),
  // and the piece beyond exactly the planes of S (and below the others) by inclusion-exclusion,
  //   piece(S) = sum over T containing S of (-1)^{|T|-|S|} U(T).
  std::array<int, 3> axis{};
  std::array<double, 3> q{};
  std::array<bool, 3> flip{};
  int k = 0;
  for (int a = 0; a < 3; ++a) {
    if (!split[a]) continue;
    axis[k] = a;
    flip[k] = p[a] < 0.0;
    q[k] = std::fabs(p[a]);
    ++k;
  }
  const int n_sub = 1 << k;
  std::array<double, 8> beyond{};
  for (int t = 0; t < n_sub; ++t) {
    const int count = __builtin_popcount(static_cast<unsigned>(t));
    if (count == 0) {
      beyond[t] = 4.0 / 3.0 * kPi * r * r * r;
    } else if (count == 1) {
      beyond[t] = sphereCapVolume(r, q[__builtin_ctz(static_cast<unsigned>(t))]);
    } else if (count == 2) {
      const int i = __builtin_ctz(static_cast<unsigned>(t));
      const int j = __builtin_ctz(static_cast<unsigned>(t & (t - 1)));
      beyond[t] = 2.0 * sphereCornerVolume(r, q[i], q[j], 0.0);
    } else {
      beyond[t] = sphereCornerVolume(r, q[0], q[1], q[2]);
    }
  }
  std::array<double, 8> piece{};
  for (int s = 0; s < n_sub; ++s) {
    double v = 0.0;
    for (int t = s; t < n_sub; t = (t + 1) | s) {
      const int extra = __builtin_popcount(static_cast<unsigned>(t & ~s));
      v += (extra & 1) ? -beyond[t] : beyond[t];
    }
    int m = 0;
    for (int i = 0; i < k; ++i) {
      const bool plus = ((s >> i) & 1) != 0;
      if (plus != flip[i]) m |= 1 << axis[i];
    }
    piece[m] = std::max(v, 0.0);
  }
  return piece;
}

namespace {

// Area of the disc segment x >= a, 0 <= a <= rho: rho^2 acos(a/rho) - a sqrt(rho^2 - a^2).
inline double discSegmentArea(double rho, double a) {
  if (a >= rho) return 0.0;
  const double q = std::sqrt((rho - a) * (rho + a));
  return rho * rho * std::atan2(q, a) - a * q;
}

// Area of the disc quadrant x >= a, y >= b, a, b >= 0 (the slice area A of the header comment):
//   ab - (b/2) q_b - (a/2) q_a + (rho^2/2)(pi/2 - asin(a/rho) - asin(b/rho)), q_a = sqrt(rho^2-a^2).
inline double discQuadrantArea(double rho, double a, double b) {
  if (a * a + b * b >= rho * rho) return 0.0;
  const double qa = std::sqrt((rho - a) * (rho + a));
  const double qb = std::sqrt((rho - b) * (rho + b));
  return std::max(a * b - 0.5 * b * qb - 0.5 * a * qa +
                      0.5 * rho * rho * (0.5 * kPi - std::atan2(a, qa) - std::atan2(b, qb)),
                  0.0);
}

}  // namespace

std::array<double, 4> discSplitAreas(double rho, const std::array<double, 2>& p,
                                     const std::array<bool, 2>& split) {
  // As sphereSplitVolumes, one dimension down: U({}) = disc, U({k}) = segment, U({0,1}) = quadrant.
  std::array<int, 2> axis{};
  std::array<double, 2> q{};
  std::array<bool, 2> flip{};
  int k = 0;
  for (int a = 0; a < 2; ++a) {
    if (!split[a]) continue;
    axis[k] = a;
    flip[k] = p[a] < 0.0;
    q[k] = std::fabs(p[a]);
    ++k;
  }
  const int n_sub = 1 << k;
  std::array<double, 4> beyond{};
  for (int t = 0; t < n_sub; ++t) {
    if (t == 0) {
      beyond[t] = kPi * rho * rho;
    } else if (t == 3) {
      beyond[t] = discQuadrantArea(rho, q[0], q[1]);
    } else {
      beyond[t] = discSegmentArea(rho, q[t == 1 ? 0 : 1]);
    }
  }
  std::array<double, 4> area{};
  for (int s = 0; s < n_sub; ++s) {
    double v = 0.0;
    for (int t = s; t < n_sub; t = (t + 1) | s) {
      const int extra = __builtin_popcount(static_cast<unsigned>(t & ~s));
      v += (extra & 1) ? -beyond[t] : beyond[t];
    }
    int m = 0;
    for (int i = 0; i < k; ++i) {
      const bool plus = ((s >> i) & 1) != 0;
      if (plus != flip[i]) m |= 1 << axis[i];
    }
    area[m] = std::max(v, 0.0);
  }
  return area;
}

}  // namespace qs::core
