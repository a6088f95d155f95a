// The taxel frame T of a taxel at p_PT with outward unit normal n_P, both in the part
// frame P (iCub skinDynLib convention, so p_TS matches the original software's numbers):
//   z = n;  y = (-n_z / n_x, 0, 1) normalised (n_x = 1e-8 when it is 0);  x = y × z;
//   origin = the taxel position.
// taxel_pose returns X_PT (maps T coordinates to P).
#pragma once

#include <cmath>

#include "engine/core/frames.h"

namespace periskin::skin {

inline Pose taxel_pose(const Vec3& p_PT, const Vec3& n_P) {
  const Vec3 z = n_P.normalized();
  const double nx = z.x() == 0.0 ? 1e-8 : z.x();
  Vec3 y(-z.z() / nx, 0.0, 1.0);
  y.normalize();
  // y is orthogonal to z by construction up to the n_x substitute; re-orthogonalise.
  y = (y - y.dot(z) * z).normalized();
  const Vec3 x = y.cross(z);
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return make_pose(p_PT, R);
}

}  // namespace periskin::skin
