// Frames, poses and units.
//
// SI units everywhere (m, s, rad, kg); any other unit is in the name (fov_deg, rate_hz).
// Drake-style monogram notation: X_WB is the pose of frame B in frame W, p_WT the position
// of point T in W, v_WS_T the velocity of S in W expressed in T. Letters: W world, R robot
// root, L link, T taxel, S stimulus, C camera, E end-effector.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace periskin {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
/// A rigid transform X_AB: maps coordinates in B to coordinates in A.
using Pose = Eigen::Isometry3d;

/// Rotation from roll-pitch-yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
inline Mat3 rotation_from_rpy(const Vec3& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
      .toRotationMatrix();
}

inline Pose make_pose(const Vec3& p, const Mat3& R = Mat3::Identity()) {
  Pose X = Pose::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

}  // namespace periskin
