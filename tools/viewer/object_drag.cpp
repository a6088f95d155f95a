// ObjectDrag: see object_drag.h.
#include "tools/viewer/object_drag.h"

#include <cmath>

namespace periskin::viewer {

bool ObjectDrag::begin(const world::PhysicsWorld& world, const Ray& ray,
                       const Vec3& view_direction_W) {
  body_.reset();
  const world::RayHit hit =
      world.ray_cast(ray.origin_W, ray.origin_W + kMaxRayLength * ray.direction_W);
  if (!hit.hit || !world.exists(hit.body)) return false;
  const world::BodyInfo& info = world.info(hit.body);
  if (info.kind != world::BodyKind::kObject || info.motion == world::Motion::kStatic) return false;
  body_ = hit.body;
  p_BG_ = world.pose(hit.body).inverse() * hit.p_W;
  plane_point_W_ = hit.p_W;
  plane_normal_W_ = view_direction_W.normalized();
  target_W_ = hit.p_W;
  return true;
}

void ObjectDrag::move(const Ray& ray) {
  if (!body_) return;
  const double denom = ray.direction_W.dot(plane_normal_W_);
  if (std::abs(denom) < 1e-9) return;
  const double s = (plane_point_W_ - ray.origin_W).dot(plane_normal_W_) / denom;
  if (s <= 0.0) return;
  target_W_ = ray.origin_W + s * ray.direction_W;
}

Vec3 ObjectDrag::grabbed_point_W(const world::PhysicsWorld& world) const {
  return body_ && world.exists(*body_) ? Vec3(world.pose(*body_) * p_BG_) : target_W_;
}

void ObjectDrag::apply(world::PhysicsWorld& world) const {
  if (!body_ || !world.exists(*body_)) return;
  Vec3 v = (target_W_ - grabbed_point_W(world)) / kTimeConstant;
  if (v.norm() > kMaxSpeed) v *= kMaxSpeed / v.norm();
  world.set_velocity(*body_, v, Vec3::Zero());
}

void ObjectDrag::end(world::PhysicsWorld& world) {
  if (body_ && world.exists(*body_) && world.info(*body_).motion == world::Motion::kKinematic)
    world.set_velocity(*body_, Vec3::Zero(), Vec3::Zero());
  body_.reset();
}

}  // namespace periskin::viewer
