// CameraIntrinsics: an ideal pinhole camera and its image, in the optical frame C
// (+z forward along the optical axis, +x right in the image, +y down).
//
// A point p_CP = (x, y, z), z > 0, projects to continuous image coordinates
//   u = fx x / z + cx,  v = fy y / z + cy,
// with (0, 0) at the top-left corner of the top-left pixel: pixel (i, j) (column i, row j)
// covers [i, i+1) x [j, j+1) and its centre is (i + 0.5, j + 0.5). The renderer samples each
// pixel at its centre. Depth is z (m along +z), rendered for near_clip < z < far_clip.
// Distortion coefficients are carried along for consumers; the renderer draws the ideal
// pinhole image.
#pragma once

#include <Eigen/Core>

#include <array>

#include "engine/core/frames.h"

namespace periskin::render {

struct CameraIntrinsics {
  int width = 320;   ///< pixels
  int height = 240;  ///< pixels
  double fx = 257.34, fy = 257.34;  ///< focal lengths, pixels
  double cx = 160.0, cy = 120.0;    ///< principal point, pixels
  double near_clip = 0.02;  ///< m
  double far_clip = 20.0;   ///< m
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  ///< Brown-Conrady k1 k2 p1 p2 k3

  /// (u, v) of p_CP; z must be > 0.
  Eigen::Vector2d project(const Vec3& p_CP) const {
    return {fx * p_CP.x() / p_CP.z() + cx, fy * p_CP.y() / p_CP.z() + cy};
  }
  /// The point at depth z on the ray through (u, v).
  Vec3 unproject(double u, double v, double z) const {
    return {(u - cx) / fx * z, (v - cy) / fy * z, z};
  }
  /// Vertical field of view (deg) for cy at the image centre.
  double vertical_fov_deg() const;

  /// Intrinsics of a camera with vertical field of view fov_deg, principal point at the
  /// centre and square pixels (for viewers).
  static CameraIntrinsics from_vertical_fov(int width, int height, double fov_deg,
                                            double near_clip = 0.01, double far_clip = 100.0);

  /// The OpenGL clip-space matrix of these intrinsics for coordinates in the optical frame:
  /// window x = u, window y = v (row 0 of the framebuffer is the image's top row), depth
  /// range [near_clip, far_clip] mapped to NDC [-1, 1]. Column-major, as glUniformMatrix4fv.
  Eigen::Matrix4f gl_projection() const;
};

}  // namespace periskin::render
