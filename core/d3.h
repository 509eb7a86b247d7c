// A plain 3-vector of doubles for the hot kernels. Eigen's Vector3d is partially vectorised
// (one 2-wide packet plus a scalar), which costs shuffles on every operation; three scalars let
// the compiler schedule freely. Same memory layout as Vec3, so arrays convert by load/store.
#pragma once

#include <cmath>

#include "core/vec.h"

namespace qs::core {

struct D3 {
  double x, y, z;
};

inline D3 load(const Vec3& v) { return {v[0], v[1], v[2]}; }
inline void store(Vec3& out, const D3& v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}
inline D3 operator+(const D3& a, const D3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline D3 operator-(const D3& a, const D3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline D3 operator-(const D3& a) { return {-a.x, -a.y, -a.z}; }
inline D3 operator*(double s, const D3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline D3& operator+=(D3& a, const D3& b) {
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
inline D3& operator-=(D3& a, const D3& b) {
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
inline double dot(const D3& a, const D3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline D3 cross(const D3& a, const D3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace qs::core
