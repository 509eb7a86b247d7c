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
  // -0.0 as +0.0: atan2(+0, -0) would be pi.
  a = std::fabs(a);
  b = std::fabs(b);
  c = std::fabs(c);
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
  std::array<double, 8> volume;
  std::array<std::array<double, 4>, 3> area;
  sphereSplitPieces(r, p, split, volume, area);
  return volume;
}

// The split, with the arctangents shared. Reflect every split axis a so that its plane lies at
// q_a = |p_a| >= 0 (swapping that axis's + and - sides: bit a of `flips`); rho_a^2 = r^2 - q_a^2
// is the cut disc's radius squared, and for two split axes a, b with q_a^2 + q_b^2 < r^2
//   h_ab = sqrt(r^2 - q_a^2 - q_b^2),  A[a][b] = atan2(h_ab, q_b) = acos(q_b / rho_a),
//   T_ab = atan2(h_ab r, q_a q_b).
// The two-plane corner. At the top z = h of G (header comment) q_a = b, q_b = a, so
// asin(a/rho) + asin(b/rho) = pi/2 and the P terms cancel; T_ab = t_a + t_b (tan t_a tan t_b
// = h^2/r^2 < 1, so the sum is one arctangent), and with C_a = (q_a/6)(rho_a^2 + 2 r^2)
//   F(q_a, q_b, 0) = G_ab = q_a q_b h_ab / 3 - C_a A[a][b] - C_b A[b][a] + (r^3/3) T_ab.
// The three-plane corner F(x, y, z) = G_xy - L, L = G(z) for the corner (x, y): there
// q_a = h_xz, q_b = h_yz, and its angles are complements of the other corners' ones:
// asin(z/s_a) = pi/2 - A[x][z], asin(z/s_b) = pi/2 - A[y][z], asin(a/rho) = pi/2 - A[z][x],
// asin(b/rho) = pi/2 - A[z][y]; t_a + t_b is one arctangent again (its tangent's denominator
// r^2 h_xz h_yz - x y z^2 > 0), and P/2 = C_z:
//   L = x y z - (z/3)(x h_xz + y h_yz) - C_x (pi/2 - A[x][z]) - C_y (pi/2 - A[y][z])
//       + C_z (A[z][x] + A[z][y] - pi/2) + (r^3/3) atan2(r z (x h_yz + y h_xz), r^2 h_xz h_yz - x y z^2).
// The disc on face a: its segment beyond line b is rho_a^2 A[a][b] - q_b h_ab, and its quadrant
// beyond lines b and c is q_b q_c - (q_b h_ab + q_c h_ac)/2 + (rho_a^2/2)(A[a][b] + A[a][c] - pi/2).
// The pieces then follow by inclusion-exclusion over the volumes U(T) beyond every plane of
// each set T of split axes (sphere, cap, 2 G_ab, F(x, y, z)), and likewise for the discs.
void sphereSplitPieces(double r, const Vec3& p, const std::array<bool, 3>& split,
                       std::array<double, 8>& volume, std::array<std::array<double, 4>, 3>& area) {
  sphereSplitPieces(r, p, (split[0] ? 1 : 0) | (split[1] ? 2 : 0) | (split[2] ? 4 : 0), volume,
                    area);
}

void sphereSplitPieces(double r, const Vec3& p, int mask, std::array<double, 8>& volume,
                       std::array<std::array<double, 4>, 3>& area) {
  // No branches but the one switch on the mask: a corner point outside the sphere gives h = 0,
  // every angle of it 0 and so a zero corner and zero segments by the same formulas, and the
  // three-plane corner is selected by a flag (so a batch of equal masks runs at full speed).
  constexpr double kHalfPi = 0.5 * kPi;
  const double r2 = r * r;
  const double r3_3 = r2 * r * (1.0 / 3.0);
  const double sphere = 4.0 / 3.0 * kPi * r2 * r;
  int flips = 0;
  double q[3], rho2[3], cf[3], cap[3];
  for (int a = 0; a < 3; ++a) {
    flips |= (p[a] < 0.0 ? 1 : 0) << a;
    q[a] = std::fabs(p[a]);
    rho2[a] = positivePart((r - q[a]) * (r + q[a]));
    cf[a] = q[a] * (1.0 / 6.0) * (rho2[a] + 2.0 * r2);
    const double d = positivePart(r - q[a]);
    cap[a] = kPi * d * d * (2.0 * r + q[a]) * (1.0 / 3.0);  // sphereCapVolume(r, q[a])
  }
  flips &= mask;
  volume.fill(0.0);
  for (auto& row : area) row.fill(0.0);
  switch (mask) {
    case 0:
      volume[0] = sphere;
      return;
    case 1:
    case 2:
    case 4: {  // one plane: the cap and the rest; a whole disc
      const int a = mask >> 1;
      volume[mask ^ flips] = cap[a];
      volume[flips] = positivePart(sphere - cap[a]);
      area[a][0] = kPi * rho2[a];
      return;
    }
    case 3:
    case 5:
    case 6: {  // two planes: one corner; a segment per disc
      const int c = (mask ^ 7) >> 1;  // the unsplit axis
      const int a = c == 0 ? 1 : 0, b = c == 2 ? 1 : 2;
      const double h = std::sqrt(positivePart((r - q[a]) * (r + q[a]) - q[b] * q[b]));
      const double ang_ab = atan2NonNegative(h, q[b]), ang_ba = atan2NonNegative(h, q[a]);
      const double t = atan2NonNegative(h * r, q[a] * q[b]);
      const double corner = 2.0 * positivePart(q[a] * q[b] * h * (1.0 / 3.0) - cf[a] * ang_ab -
                                               cf[b] * ang_ba + r3_3 * t);  // 2 G_ab
      const double seg_ab = positivePart(rho2[a] * ang_ab - q[b] * h);  // on face a
      const double seg_ba = positivePart(rho2[b] * ang_ba - q[a] * h);  // on face b
      const int ba = 1 << a, bb = 1 << b;
      volume[(ba | bb) ^ flips] = corner;
      volume[ba ^ flips] = positivePart(cap[a] - corner);
      volume[bb ^ flips] = positivePart(cap[b] - corner);
      volume[flips] = positivePart(sphere - cap[a] - cap[b] + corner);
      // On face a the line is b's plane (index bit 0 if b < c, else 1), on face b it is a's:
      // the segment beyond it, the rest of the disc before it.
      const int fa = (flips >> a) & 1, fb = (flips >> b) & 1;
      const int kb = b < c ? 0 : 1, ka = a < c ? 0 : 1;
      area[a][(1 ^ fb) << kb] = seg_ab;
      area[a][fb << kb] = positivePart(kPi * rho2[a] - seg_ab);
      area[b][(1 ^ fa) << ka] = seg_ba;
      area[b][fa << ka] = positivePart(kPi * rho2[b] - seg_ba);
      return;
    }
    default:
      break;
  }
  // Three planes: the three two-plane corners, then the three-plane one.
  double h[3][3], ang[3][3], g[3][3];
  for (int a = 0; a < 3; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      const double hab = std::sqrt(positivePart((r - q[a]) * (r + q[a]) - q[b] * q[b]));
      h[a][b] = h[b][a] = hab;
      ang[a][b] = atan2NonNegative(hab, q[b]);
      ang[b][a] = atan2NonNegative(hab, q[a]);
      const double t = atan2NonNegative(hab * r, q[a] * q[b]);
      g[a][b] = q[a] * q[b] * hab * (1.0 / 3.0) - cf[a] * ang[a][b] - cf[b] * ang[b][a] + r3_3 * t;
    }
  }
  const double x = q[0], y = q[1], z = q[2];
  const double hxz = h[0][2], hyz = h[1][2];
  const bool triple = ((r - x) * (r + x) - y * y - z * z > 0.0) & (h[0][1] > 0.0) & (hxz > 0.0) &
                      (hyz > 0.0);
  const double t = atan2NonNegative(r * z * (x * hyz + y * hxz),
                                    positivePart(r2 * hxz * hyz - x * y * z * z));
  const double low = x * y * z - z * (1.0 / 3.0) * (x * hxz + y * hyz) -
                     cf[0] * (kHalfPi - ang[0][2]) - cf[1] * (kHalfPi - ang[1][2]) +
                     cf[2] * (ang[2][0] + ang[2][1] - kHalfPi) + r3_3 * t;
  // U(T), T a set of axes (bit a): sphere, caps, 2 G_ab, F(x, y, z).
  const double u1 = cap[0], u2 = cap[1], u4 = cap[2];
  const double u3 = 2.0 * positivePart(g[0][1]), u5 = 2.0 * positivePart(g[0][2]),
               u6 = 2.0 * positivePart(g[1][2]);
  const double u7 = triple ? positivePart(g[0][1] - low) : 0.0;
  // The piece beyond exactly the planes of S (reflected) is the sum over T >= S of
  // (-1)^{|T \ S|} U(T); it is the piece m = S ^ flips.
  volume[0 ^ flips] = positivePart(sphere - u1 - u2 + u3 - u4 + u5 + u6 - u7);
  volume[1 ^ flips] = positivePart(u1 - u3 - u5 + u7);
  volume[2 ^ flips] = positivePart(u2 - u3 - u6 + u7);
  volume[3 ^ flips] = positivePart(u3 - u7);
  volume[4 ^ flips] = positivePart(u4 - u5 - u6 + u7);
  volume[5 ^ flips] = positivePart(u5 - u7);
  volume[6 ^ flips] = positivePart(u6 - u7);
  volume[7 ^ flips] = u7;
  // Disc pieces on every face, indexed by k (bit 0: lower other axis, bit 1: higher), likewise
  // from the disc, its two segments and its quadrant.
  for (int a = 0; a < 3; ++a) {
    const int b = a == 0 ? 1 : 0, c = a == 2 ? 1 : 2;  // the other axes, b < c
    const int kflips = ((flips >> b) & 1) | (((flips >> c) & 1) << 1);
    const double w0 = kPi * rho2[a];
    const double w1 = positivePart(rho2[a] * ang[a][b] - q[b] * h[a][b]);
    const double w2 = positivePart(rho2[a] * ang[a][c] - q[c] * h[a][c]);
    const double quadrant = positivePart(q[b] * q[c] - 0.5 * (q[b] * h[a][b] + q[c] * h[a][c]) +
                                         0.5 * rho2[a] * (ang[a][b] + ang[a][c] - kHalfPi));
    const double w3 = triple ? quadrant : 0.0;
    area[a][kflips] = positivePart(w0 - w1 - w2 + w3);
    area[a][1 ^ kflips] = positivePart(w1 - w3);
    area[a][2 ^ kflips] = positivePart(w2 - w3);
    area[a][3 ^ kflips] = w3;
  }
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
