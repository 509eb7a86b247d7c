// sphereSplitPieces (sphere_box.cpp, where the formulas are derived) in SIMD lanes. Every
// expression is the scalar one, term for term and in the same order; table lookups and the
// flip-dependent output slots become selects, larger/smaller plain comparisons with the same
// results (maxsd/minsd return the second operand unless the first is larger/smaller). The test
// sphere_split_lanes_test.cpp checks the bits against the scalar function for every mask.
#include "core/sphere_split_lanes.h"

#include <cmath>
#include <numbers>

#include "core/sphere_box.h"
#include "core/split_mask.h"

namespace qs::core {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = 0.5 * kPi;

// sphere_box.h's larger / smaller / positivePart as plain comparisons (its SSE2 intrinsics
// would keep the loop scalar); the same results.
inline double largerLane(double a, double b) { return a > b ? a : b; }
inline double smallerLane(double a, double b) { return a < b ? a : b; }
inline double positiveLane(double v) { return largerLane(v, 0.0); }

// atan2NonNegative (sphere_box.h) with its tables as selects.
inline double atan2Lane(double y, double x) {
  const double num = smallerLane(y, x), den = largerLane(y, x);
  const bool swap = y > x;
  const bool pos = den > 0.0;
  const bool id2 = pos & (num >= 0.6875 * den);
  const bool id1 = pos & (num >= 0.4375 * den) & !id2;
  const double c = id2 ? 1.0 : (id1 ? 0.5 : 0.0);
  const double hi = id2 ? 7.85398163397448278999e-01 : (id1 ? 4.63647609000806093515e-01 : 0.0);
  const double lo = id2 ? 3.06161699786838301793e-17 : (id1 ? 2.26987774529616870924e-17 : 0.0);
  const double u = (num - c * den) / largerLane(den + c * num, 4.9406564584124654e-324);
  const double a = atanReduced(u, hi, lo);
  const double base = swap ? 1.57079632679489655800e+00 : 0.0;
  const double sign = swap ? -1.0 : 1.0;
  const double base_lo = swap ? 6.12323399573676603587e-17 : 0.0;
  return base + sign * (a - base_lo);
}

// What every case uses, per axis (as the scalar prologue computes it for all three axes).
struct Axis {
  bool flip;  // p < 0 (only meaningful on split axes)
  double q, rho2, cf, cap;
};
inline Axis axisOf(double r, double r2, double p) {
  Axis x;
  x.flip = p < 0.0;
  x.q = std::fabs(p);
  x.rho2 = positiveLane((r - x.q) * (r + x.q));
  x.cf = x.q * (1.0 / 6.0) * (x.rho2 + 2.0 * r2);
  const double d = positiveLane(r - x.q);
  x.cap = kPi * d * d * (2.0 * r + x.q) * (1.0 / 3.0);
  return x;
}

// The disc on a face of a three-plane split (its other axes b < c): the pieces from the disc,
// its two segments and its quadrant, in slot j ^ (flip_b | flip_c << 1).
struct FacePieces {
  double j0, j1, j2, j3;
};
inline FacePieces face(double rho2, double qb, double qc, double hb, double hc, double angb,
                       double angc, bool triple, bool fb, bool fc) {
  const double w0 = kPi * rho2;
  const double w1 = positiveLane(rho2 * angb - qb * hb);
  const double w2 = positiveLane(rho2 * angc - qc * hc);
  const double quadrant = positiveLane(qb * qc - 0.5 * (qb * hb + qc * hc) +
                                       0.5 * rho2 * (angb + angc - kHalfPi));
  const double w3 = triple ? quadrant : 0.0;
  const double W0 = positiveLane(w0 - w1 - w2 + w3), W1 = positiveLane(w1 - w3);
  const double W2 = positiveLane(w2 - w3);
  return {fc ? (fb ? w3 : W2) : (fb ? W1 : W0), fc ? (fb ? W2 : w3) : (fb ? W0 : W1),
          fc ? (fb ? W1 : W0) : (fb ? w3 : W2), fc ? (fb ? W0 : W1) : (fb ? W2 : w3)};
}

template <int kMask>
[[gnu::target_clones("avx512f", "avx2", "default")]] void splitLanes(int count, SplitBatch& b) {
#pragma omp simd
  for (int k = 0; k < count; ++k) {
    const double r = b.r[k];
    const double r2 = r * r;
    const double r3_3 = r2 * r * (1.0 / 3.0);
    const double sphere = 4.0 / 3.0 * kPi * r2 * r;
    const Axis ax[3] = {axisOf(r, r2, b.px[k]), axisOf(r, r2, b.py[k]), axisOf(r, r2, b.pz[k])};
    double vol[8] = {0, 0, 0, 0, 0, 0, 0, 0};
    double ar[3][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}};
    if constexpr (kMask == 0) {
      vol[0] = sphere;
    } else if constexpr (kMask == 1 || kMask == 2 || kMask == 4) {
      // One plane: the cap and the rest; a whole disc.
      constexpr int a = kMask >> 1;
      const double cap = ax[a].cap;
      const double rest = positiveLane(sphere - cap);
      vol[0] = ax[a].flip ? cap : rest;
      vol[kMask] = ax[a].flip ? rest : cap;
      ar[a][0] = kPi * ax[a].rho2;
    } else if constexpr (kMask == 3 || kMask == 5 || kMask == 6) {
      // Two planes: one corner; a segment per disc.
      constexpr int c = (kMask ^ 7) >> 1;
      constexpr int a = c == 0 ? 1 : 0, bx = c == 2 ? 1 : 2;
      const Axis& A = ax[a];
      const Axis& B = ax[bx];
      const double h = std::sqrt(positiveLane((r - A.q) * (r + A.q) - B.q * B.q));
      const double ang_ab = atan2Lane(h, B.q), ang_ba = atan2Lane(h, A.q);
      const double t = atan2Lane(h * r, A.q * B.q);
      const double corner = 2.0 * positiveLane(A.q * B.q * h * (1.0 / 3.0) - A.cf * ang_ab -
                                               B.cf * ang_ba + r3_3 * t);
      const double seg_ab = positiveLane(A.rho2 * ang_ab - B.q * h);
      const double seg_ba = positiveLane(B.rho2 * ang_ba - A.q * h);
      const double only_a = positiveLane(A.cap - corner);
      const double only_b = positiveLane(B.cap - corner);
      const double neither = positiveLane(sphere - A.cap - B.cap + corner);
      // Slot m holds the piece beyond the planes S = m ^ flips.
#pragma GCC unroll 8
      for (int m = 0; m < 4; ++m) {
        const bool sa = ((m & 1) != 0) != A.flip, sb = ((m & 2) != 0) != B.flip;
        vol[((m & 1) << a) | (((m >> 1) & 1) << bx)] =
            sa ? (sb ? corner : only_a) : (sb ? only_b : neither);
      }
      constexpr int kb = bx < c ? 0 : 1, ka = a < c ? 0 : 1;
      const double rest_a = positiveLane(kPi * A.rho2 - seg_ab);
      const double rest_b = positiveLane(kPi * B.rho2 - seg_ba);
      ar[a][0] = B.flip ? seg_ab : rest_a;  // bit kb clear: beyond b's line iff flipped
      ar[a][1 << kb] = B.flip ? rest_a : seg_ab;
      ar[bx][0] = A.flip ? seg_ba : rest_b;
      ar[bx][1 << ka] = A.flip ? rest_b : seg_ba;
    } else {
      // Three planes: the three two-plane corners, then the three-plane one.
      const double q0 = ax[0].q, q1 = ax[1].q, q2 = ax[2].q;
      const double h01 = std::sqrt(positiveLane((r - q0) * (r + q0) - q1 * q1));
      const double h02 = std::sqrt(positiveLane((r - q0) * (r + q0) - q2 * q2));
      const double h12 = std::sqrt(positiveLane((r - q1) * (r + q1) - q2 * q2));
      const double a01 = atan2Lane(h01, q1), a10 = atan2Lane(h01, q0);
      const double a02 = atan2Lane(h02, q2), a20 = atan2Lane(h02, q0);
      const double a12 = atan2Lane(h12, q2), a21 = atan2Lane(h12, q1);
      const double t01 = atan2Lane(h01 * r, q0 * q1);
      const double t02 = atan2Lane(h02 * r, q0 * q2);
      const double t12 = atan2Lane(h12 * r, q1 * q2);
      const double cf0 = ax[0].cf, cf1 = ax[1].cf, cf2 = ax[2].cf;
      const double g01 = q0 * q1 * h01 * (1.0 / 3.0) - cf0 * a01 - cf1 * a10 + r3_3 * t01;
      const double g02 = q0 * q2 * h02 * (1.0 / 3.0) - cf0 * a02 - cf2 * a20 + r3_3 * t02;
      const double g12 = q1 * q2 * h12 * (1.0 / 3.0) - cf1 * a12 - cf2 * a21 + r3_3 * t12;
      const double x = q0, y = q1, z = q2;
      const double hxz = h02, hyz = h12;
      // (r - x)(r + x) - y^2 - z^2 > 0 and every h > 0, as one comparison (no operand is NaN).
      const bool triple =
          smallerLane(smallerLane((r - x) * (r + x) - y * y - z * z, h01), smallerLane(hxz, hyz)) > 0.0;
      const double t = atan2Lane(r * z * (x * hyz + y * hxz),
                                 positiveLane(r2 * hxz * hyz - x * y * z * z));
      const double low = x * y * z - z * (1.0 / 3.0) * (x * hxz + y * hyz) -
                         cf0 * (kHalfPi - a02) - cf1 * (kHalfPi - a12) +
                         cf2 * (a20 + a21 - kHalfPi) + r3_3 * t;
      const double u1 = ax[0].cap, u2 = ax[1].cap, u4 = ax[2].cap;
      const double u3 = 2.0 * positiveLane(g01), u5 = 2.0 * positiveLane(g02),
                   u6 = 2.0 * positiveLane(g12);
      const double u7 = triple ? positiveLane(g01 - low) : 0.0;
      const double v[8] = {positiveLane(sphere - u1 - u2 + u3 - u4 + u5 + u6 - u7),
                           positiveLane(u1 - u3 - u5 + u7),
                           positiveLane(u2 - u3 - u6 + u7),
                           positiveLane(u3 - u7),
                           positiveLane(u4 - u5 - u6 + u7),
                           positiveLane(u5 - u7),
                           positiveLane(u6 - u7),
                           u7};
      const bool f0 = ax[0].flip, f1 = ax[1].flip, f2 = ax[2].flip;
#pragma GCC unroll 8
      for (int m = 0; m < 8; ++m) {
        // v[m ^ flips] as a select tree on the three flipped bits.
        const bool s0 = ((m & 1) != 0) != f0, s1 = ((m & 2) != 0) != f1, s2 = ((m & 4) != 0) != f2;
        const double lo_z = s1 ? (s0 ? v[3] : v[2]) : (s0 ? v[1] : v[0]);
        const double hi_z = s1 ? (s0 ? v[7] : v[6]) : (s0 ? v[5] : v[4]);
        vol[m] = s2 ? hi_z : lo_z;
      }
      // Disc pieces on every face a (b < c its other axes).
      const FacePieces fx = face(ax[0].rho2, q1, q2, h01, h02, a01, a02, triple, f1, f2);
      const FacePieces fy = face(ax[1].rho2, q0, q2, h01, h12, a10, a12, triple, f0, f2);
      const FacePieces fz = face(ax[2].rho2, q0, q1, h02, h12, a20, a21, triple, f0, f1);
      ar[0][0] = fx.j0, ar[0][1] = fx.j1, ar[0][2] = fx.j2, ar[0][3] = fx.j3;
      ar[1][0] = fy.j0, ar[1][1] = fy.j1, ar[1][2] = fy.j2, ar[1][3] = fy.j3;
      ar[2][0] = fz.j0, ar[2][1] = fz.j1, ar[2][2] = fz.j2, ar[2][3] = fz.j3;
    }
#pragma GCC unroll 8
    for (int m = 0; m < 8; ++m) b.volume[m][k] = vol[m];
#pragma GCC unroll 8
    for (int a = 0; a < 3; ++a) {
#pragma GCC unroll 8
      for (int j = 0; j < 4; ++j) b.area[a][j][k] = ar[a][j];
    }
  }
}

}  // namespace

void sphereSplitLanes(int mask, int count, SplitBatch& b) {
  withSplitMask(mask, [&](auto m) __attribute__((always_inline)) { splitLanes<m()>(count, b); });
}

}  // namespace qs::core
