// OrbitCamera: the viewer's camera, orbiting a target point in the world W.
//
// State: target p_WT (m), distance (m), yaw and pitch (rad): the eye sits at
//   p_WE = p_WT + distance (cos pitch cos yaw, cos pitch sin yaw, sin pitch),
// looking at the target with W's +z up in the picture. X_WC is the optical frame of
// engine/render (+z forward, +x right, +y down). Pixels: (u, v) in window pixels from the
// top-left corner, the convention of render::CameraIntrinsics. Vertical field of view 45 deg.
#pragma once

#include "engine/core/frames.h"
#include "engine/render/renderer.h"

namespace periskin::viewer {

struct Ray {
  Vec3 origin_W = Vec3::Zero();
  Vec3 direction_W = Vec3::UnitX();  ///< unit
};

class OrbitCamera {
 public:
  static constexpr double kFovDeg = 45.0;

  Vec3 target_W{0.0, 0.0, 0.0};
  double distance = 1.0;  ///< m, >= kMinDistance
  double yaw = 0.0;       ///< rad, about W's +z
  double pitch = 0.3;     ///< rad, clamped to (-89, 89) deg

  static constexpr double kMinDistance = 0.05;

  Vec3 eye_W() const;
  Pose X_WC() const;
  render::CameraView view(int width, int height) const;
  /// The ray from the eye through window pixel (u, v).
  Ray ray(int width, int height, double u, double v) const;
  /// (u, v) of a world point and its depth z_C (m; <= 0: behind the eye).
  Eigen::Vector2d project(int width, int height, const Vec3& p_W, double* z_C = nullptr) const;

  /// Mouse gestures, in window pixels: orbit (yaw/pitch), pan (target in the view plane,
  /// scaled so that the target point follows the cursor), zoom (factor per wheel step).
  void orbit(double du, double dv);
  void pan(int height, double du, double dv);
  void zoom(double wheel_steps);
};

}  // namespace periskin::viewer
