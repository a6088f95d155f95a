// Signed distance functions of the primitive shapes and sphere tracing along a ray: an
// independent ground truth for the analytic ray-primitive queries (shape_queries.h), used by
// tests and by `periskin bench skin` where the analytic code and Bullet disagree.
//
// Shapes are in their own frame S (cylinders and capsules along +z, world/world_spec.h).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/frames.h"
#include "engine/world/world_spec.h"

namespace periskin::skin {

/// Signed distance (m) of point p_S to the surface of shape s (negative inside).
inline double signed_distance(const world::ShapeSpec& s, const Vec3& p) {
  switch (s.type) {
    case world::ShapeType::kSphere:
      return p.norm() - s.radius;
    case world::ShapeType::kBox: {
      const Vec3 q = p.cwiseAbs() - 0.5 * s.size;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case world::ShapeType::kCylinder: {
      const Eigen::Vector2d d(std::hypot(p.x(), p.y()) - s.radius, std::abs(p.z()) - 0.5 * s.length);
      return std::min(std::max(d.x(), d.y()), 0.0) + d.cwiseMax(0.0).norm();
    }
    case world::ShapeType::kCapsule: {
      const Vec3 c(0, 0, std::clamp(p.z(), -0.5 * s.length, 0.5 * s.length));
      return (p - c).norm() - s.radius;
    }
  }
  return 1e9;
}

/// First hit t in [0, t_max] of the ray o_W + t d_W (d_W unit) with shape s at X_WS, by
/// sphere tracing to within `tolerance` m; +inf when it misses.
inline double march_ray(const world::ShapeSpec& s, const Pose& X_WS, const Vec3& o_W,
                        const Vec3& d_W, double t_max, double tolerance = 1e-9,
                        int max_iterations = 200000) {
  const Pose X_SW = X_WS.inverse();
  const Vec3 o = X_SW * o_W;
  const Vec3 d = X_SW.linear() * d_W;
  double t = 0.0;
  for (int i = 0; i < max_iterations && t <= t_max; ++i) {
    const double f = signed_distance(s, o + t * d);
    if (f < tolerance) return t;
    t += f;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace periskin::skin
