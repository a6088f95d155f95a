#include "engine/render/camera_intrinsics.h"

#include <cmath>

namespace periskin::render {

double CameraIntrinsics::vertical_fov_deg() const {
  return 2.0 * std::atan(0.5 * height / fy) * 180.0 / M_PI;
}

CameraIntrinsics CameraIntrinsics::from_vertical_fov(int width, int height, double fov_deg,
                                                     double near_clip, double far_clip) {
  CameraIntrinsics k;
  k.width = width;
  k.height = height;
  k.fy = 0.5 * height / std::tan(0.5 * fov_deg * M_PI / 180.0);
  k.fx = k.fy;
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.near_clip = near_clip;
  k.far_clip = far_clip;
  return k;
}

Eigen::Matrix4f CameraIntrinsics::gl_projection() const {
  // x_ndc = 2u/W - 1 and y_ndc = 2v/H - 1 with u, v the pinhole projection; w_clip = z.
  const double n = near_clip, f = far_clip;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * fx / width;
  P(0, 2) = 2.0 * cx / width - 1.0;
  P(1, 1) = 2.0 * fy / height;
  P(1, 2) = 2.0 * cy / height - 1.0;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = 1.0;
  return P.cast<float>();
}

}  // namespace periskin::render
