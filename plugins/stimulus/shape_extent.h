// The extent of a primitive shape from its centre along a direction: the distance from the
// shape's centre to its boundary along the ray in unit direction u (world frame, the shape's
// orientation R_WB). For a sphere this is the radius; for boxes, cylinders and capsules it
// depends on the orientation. Used by the stimulus plugins to place an object so that its
// surface on the line through its centre reaches a point, and to measure the gap along that
// line.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/core/frames.h"
#include "engine/world/world_spec.h"

namespace periskin::plugins {

inline double shape_extent(const world::ShapeSpec& s, const Mat3& R_WB, const Vec3& u_W) {
  const Vec3 d = R_WB.transpose() * u_W.normalized();  // in the shape's frame
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto slab = [&](double half, double c) { return std::abs(c) > 1e-12 ? half / std::abs(c) : kInf; };
  const double radial = std::sqrt(d.x() * d.x() + d.y() * d.y());
  switch (s.type) {
    case world::ShapeType::kSphere:
      return s.radius;
    case world::ShapeType::kBox:
      return std::min({slab(0.5 * s.size.x(), d.x()), slab(0.5 * s.size.y(), d.y()),
                       slab(0.5 * s.size.z(), d.z())});
    case world::ShapeType::kCylinder:
      return std::min(slab(s.radius, radial), slab(0.5 * s.length, d.z()));
    case world::ShapeType::kCapsule: {
      const double t_side = slab(s.radius, radial);
      if (std::abs(t_side * d.z()) <= 0.5 * s.length) return t_side;
      // Through a cap: the sphere of radius r around (0, 0, +-L/2).
      const Vec3 c(0, 0, std::copysign(0.5 * s.length, d.z()));
      const double b = d.dot(c);
      return b + std::sqrt(std::max(0.0, b * b - c.squaredNorm() + s.radius * s.radius));
    }
  }
  return s.radius;
}

}  // namespace periskin::plugins
