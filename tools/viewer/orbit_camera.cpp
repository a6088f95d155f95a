// OrbitCamera: see orbit_camera.h.
#include "tools/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

namespace periskin::viewer {
namespace {
constexpr double kMaxPitch = 89.0 * M_PI / 180.0;
constexpr double kRadPerPixel = 0.008;
}  // namespace

Vec3 OrbitCamera::eye_W() const {
  const double p = std::clamp(pitch, -kMaxPitch, kMaxPitch);
  return target_W + std::max(distance, kMinDistance) *
                        Vec3(std::cos(p) * std::cos(yaw), std::cos(p) * std::sin(yaw), std::sin(p));
}

Pose OrbitCamera::X_WC() const {
  const Vec3 eye = eye_W();
  const Vec3 z = (target_W - eye).normalized();
  const Vec3 x = z.cross(Vec3::UnitZ()).normalized();  // right (pitch is kept off +-90 deg)
  const Vec3 y = z.cross(x);                          // down
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return make_pose(eye, R);
}

render::CameraView OrbitCamera::view(int width, int height) const {
  render::CameraView v;
  v.intrinsics = render::CameraIntrinsics::from_vertical_fov(width, height, kFovDeg, 0.01, 100.0);
  v.X_WC = X_WC();
  return v;
}

Ray OrbitCamera::ray(int width, int height, double u, double v) const {
  const render::CameraView cv = view(width, height);
  Ray r;
  r.origin_W = cv.X_WC.translation();
  r.direction_W = (cv.X_WC.linear() * cv.intrinsics.unproject(u, v, 1.0)).normalized();
  return r;
}

Eigen::Vector2d OrbitCamera::project(int width, int height, const Vec3& p_W, double* z_C) const {
  const render::CameraView cv = view(width, height);
  const Vec3 p_C = cv.X_WC.inverse() * p_W;
  if (z_C) *z_C = p_C.z();
  if (p_C.z() <= 0.0) return {-1.0, -1.0};
  return cv.intrinsics.project(p_C);
}

void OrbitCamera::orbit(double du, double dv) {
  yaw -= du * kRadPerPixel;
  pitch = std::clamp(pitch + dv * kRadPerPixel, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::pan(int height, double du, double dv) {
  // Metres per pixel at the target's depth.
  const double m_per_px = 2.0 * distance * std::tan(kFovDeg * M_PI / 360.0) / std::max(height, 1);
  const Mat3 R = X_WC().linear();
  target_W += R * Vec3(-du * m_per_px, -dv * m_per_px, 0.0);
}

void OrbitCamera::zoom(double wheel_steps) {
  distance = std::max(kMinDistance, distance * std::pow(0.9, wheel_steps));
}

}  // namespace periskin::viewer
