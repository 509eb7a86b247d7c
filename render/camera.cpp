#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace qs::render {

namespace {
constexpr float kHalfPi = 1.57079632679f;
constexpr float kPi = 3.14159265359f;
}  // namespace

const char* viewPresetName(ViewPreset view) {
  switch (view) {
    case ViewPreset::kX: return "x";
    case ViewPreset::kY: return "y";
    case ViewPreset::kZ: return "z";
    case ViewPreset::kIso: break;
  }
  return "iso";
}

bool parseViewPreset(const std::string& name, ViewPreset& view) {
  if (name == "iso") view = ViewPreset::kIso;
  else if (name == "x") view = ViewPreset::kX;
  else if (name == "y") view = ViewPreset::kY;
  else if (name == "z") view = ViewPreset::kZ;
  else return false;
  return true;
}

void viewBasis(const Camera& c, Eigen::Vector3f& right, Eigen::Vector3f& up,
               Eigen::Vector3f& back) {
  const float cy = std::cos(c.yaw), sy = std::sin(c.yaw);
  const float cp = std::cos(c.pitch), sp = std::sin(c.pitch);
  back = Eigen::Vector3f(cp * cy, cp * sy, sp);
  right = Eigen::Vector3f(-sy, cy, 0.0f);
  up = back.cross(right);
}

Eigen::Vector3f eyePosition(const Camera& c) {
  Eigen::Vector3f r, u, b;
  viewBasis(c, r, u, b);
  return c.target + c.distance * b;
}

Eigen::Matrix4f viewMatrix(const Camera& c) {
  Eigen::Vector3f r, u, b;
  viewBasis(c, r, u, b);
  const Eigen::Vector3f eye = c.target + c.distance * b;
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = r.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = b.transpose();
  m(0, 3) = -r.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = -b.dot(eye);
  return m;
}

Eigen::Matrix4f perspectiveMatrix(float fov_y, float aspect, float near, float far) {
  const float f = 1.0f / std::tan(0.5f * fov_y);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = f / aspect;
  m(1, 1) = f;
  m(2, 2) = (far + near) / (near - far);
  m(2, 3) = 2.0f * far * near / (near - far);
  m(3, 2) = -1.0f;
  return m;
}

Eigen::Vector3f projectToPixel(const Camera& c, const Eigen::Vector3f& p, int width,
                               int height) {
  const Eigen::Vector4f v = viewMatrix(c) * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.0f);
  const float depth = -v.z();
  const float f = 1.0f / std::tan(0.5f * c.fov_y);
  const float aspect = static_cast<float>(width) / height;
  const float nx = f / aspect * v.x() / depth;  // normalised device coordinates
  const float ny = f * v.y() / depth;
  return Eigen::Vector3f(0.5f * (nx + 1.0f) * width, 0.5f * (1.0f - ny) * height, depth);
}

Camera frameBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, ViewPreset view,
                float aspect, float margin) {
  Camera c;
  switch (view) {
    case ViewPreset::kX: c.yaw = kPi; c.pitch = 0.0f; break;
    case ViewPreset::kY: c.yaw = -kHalfPi; c.pitch = 0.0f; break;
    case ViewPreset::kZ: c.yaw = -kHalfPi; c.pitch = kHalfPi; break;
    case ViewPreset::kIso: c.yaw = -1.05f; c.pitch = 0.42f; break;
  }
  c.target = 0.5f * (lo + hi);
  Eigen::Vector3f r, u, b;
  viewBasis(c, r, u, b);
  // A corner at (x, y, z) in the view basis relative to the target is inside the view when
  // |x| <= (d - z) tan(fov_x / 2) and |y| <= (d - z) tan(fov_y / 2): the smallest distance d
  // that holds all eight corners follows corner by corner.
  const float free = std::max(0.05f, 1.0f - 2.0f * margin);
  const float ty = std::tan(0.5f * c.fov_y) * free;
  const float tx = std::tan(0.5f * c.fov_y) * aspect * free;
  float d = 0.0f;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3f p((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                            (k & 4) ? hi.z() : lo.z());
    const Eigen::Vector3f q = p - c.target;
    d = std::max(d, std::max(std::abs(q.dot(r)) / tx, std::abs(q.dot(u)) / ty) + q.dot(b));
  }
  c.distance = std::max(d, 1e-6f);
  return c;
}

void orbit(Camera& c, float d_yaw, float d_pitch) {
  c.yaw = std::remainder(c.yaw + d_yaw, 2.0f * kPi);
  c.pitch = std::clamp(c.pitch + d_pitch, -kHalfPi, kHalfPi);
}

void pan(Camera& c, float dx, float dy) {
  Eigen::Vector3f r, u, b;
  viewBasis(c, r, u, b);
  const float h = 2.0f * c.distance * std::tan(0.5f * c.fov_y);
  c.target += (-dx * h) * r + (-dy * h) * u;
}

void zoom(Camera& c, float factor) { c.distance = std::max(c.distance * factor, 1e-6f); }

}  // namespace qs::render
