// Exact geometric queries on the world's primitive shapes (world::ShapeSpec), in the
// shape's own frame S: sphere centred at the origin; box with half extents size/2; cylinder
// and capsule with their axis along +z, centred at the origin (cylinder: length = full
// length; capsule: length = distance between the cap centres).
//
//   ray_entry(shape, o_S, d_S, t_max): the smallest t in [0, t_max] with o + t d on or in the
//     shape (d unit, m); 0 when o is inside; nullopt for a miss. Analytic: quadratic for
//     sphere, cylinder side and capsule caps, slabs for box faces and cylinder discs.
//   closest_point(shape, q_S): the point of the solid shape nearest to q (q itself when
//     inside).
//   bounding_radius(shape): radius of the smallest origin-centred sphere holding it (m).
// Double precision throughout; no Bullet.
#pragma once

#include <optional>

#include "engine/core/frames.h"
#include "engine/world/world_spec.h"

namespace periskin::skin {

std::optional<double> ray_entry(const world::ShapeSpec& shape, const Vec3& o_S, const Vec3& d_S,
                                double t_max);
Vec3 closest_point(const world::ShapeSpec& shape, const Vec3& q_S);
double bounding_radius(const world::ShapeSpec& shape);
/// True when the shape has a positive size (robot links without a primitive have none).
bool has_volume(const world::ShapeSpec& shape);

}  // namespace periskin::skin
