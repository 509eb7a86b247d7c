// The orbit camera: a target point, a distance and two angles, z up (gravity along -z).
//   eye = target + distance * (cos(pitch) cos(yaw), cos(pitch) sin(yaw), sin(pitch))
// The view basis is built from the angles directly (right = (-sin yaw, cos yaw, 0)), so looking
// straight down (pitch = 90 deg) is as well defined as any other view.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>

namespace qs::render {

struct Camera {
  Eigen::Vector3f target = Eigen::Vector3f::Zero();  // m
  float distance = 1.0f;                             // m, eye to target
  float yaw = -1.5707963f;                           // rad, azimuth of the eye about z
  float pitch = 0.0f;                                // rad, elevation of the eye, |pitch| <= pi/2
  float fov_y = 0.6f;                                // rad, vertical field of view
};

// Presets: along x (eye on the -x side), along y (eye on -y, x to the right), along z (looking
// down, x to the right, y up on screen), and an isometric-like default from (+x, -y, +z).
enum class ViewPreset { kIso, kX, kY, kZ };
const char* viewPresetName(ViewPreset view);
// "iso", "x", "y", "z". False if unknown.
bool parseViewPreset(const std::string& name, ViewPreset& view);

// A camera looking in the preset direction whose view just holds the box [lo, hi] (with a
// margin fraction of the view left free on each side) at the given aspect ratio (width/height).
Camera frameBox(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, ViewPreset view,
                float aspect, float margin = 0.08f);

// Interaction: angles in rad; pan by fractions of the view height at the target's depth;
// zoom multiplies the distance by `factor` (< 1 moves closer).
void orbit(Camera& camera, float d_yaw, float d_pitch);
void pan(Camera& camera, float dx, float dy);
void zoom(Camera& camera, float factor);

Eigen::Vector3f eyePosition(const Camera& camera);
// Right, up and back (towards the eye) unit vectors of the view.
void viewBasis(const Camera& camera, Eigen::Vector3f& right, Eigen::Vector3f& up,
               Eigen::Vector3f& back);
Eigen::Matrix4f viewMatrix(const Camera& camera);
Eigen::Matrix4f perspectiveMatrix(float fov_y, float aspect, float near, float far);

// Pixel position (x right, y down from the top-left corner, pixel centres at k + 0.5) of a world
// point in a view of the given size; z of the result is the point's distance along the view
// direction (negative behind the eye). For picking and tests.
Eigen::Vector3f projectToPixel(const Camera& camera, const Eigen::Vector3f& p, int width,
                               int height);

}  // namespace qs::render
