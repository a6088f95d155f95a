// ObjectDrag: moving a world object with the mouse.
//
// Picking: the ray through the cursor (OrbitCamera::ray) is cast into the PhysicsWorld
// (PhysicsWorld::ray_cast); the closest hit is grabbed when it is a dynamic or kinematic
// world object (robot links and static objects are not draggable). The grabbed point G
// (p_BG, in the body frame B) then follows the cursor in the plane through G facing the
// camera (normal = the camera's +z_C at the grab).
//
// Drag (a velocity servo, for dynamic and kinematic bodies alike): before every physics
// step the body gets the linear velocity v = (p_target - p_WG) / kTimeConstant, clamped to
// kMaxSpeed, and no angular velocity (PhysicsWorld::set_velocity: a kinematic body moves
// along it, a dynamic one starts the step with it), so the skin sees a moving stimulus with
// a consistent velocity (D and TTC). On release a kinematic body stops, a dynamic one keeps
// its velocity (it can be thrown) and falls.
#pragma once

#include <optional>
#include <string>

#include "engine/world/physics_world.h"
#include "tools/viewer/orbit_camera.h"

namespace periskin::viewer {

class ObjectDrag {
 public:
  static constexpr double kTimeConstant = 0.05;  ///< s
  static constexpr double kMaxSpeed = 1.5;       ///< m/s
  static constexpr double kMaxRayLength = 100.0; ///< m

  /// Grabs the object under the ray; false (nothing grabbed) for no hit or a body that is
  /// not a dynamic/kinematic object.
  bool begin(const world::PhysicsWorld& world, const Ray& ray, const Vec3& view_direction_W);
  /// The cursor moved: the target is where the ray meets the drag plane (unchanged when the
  /// ray is parallel to it or meets it behind the eye).
  void move(const Ray& ray);
  void end(world::PhysicsWorld& world);
  /// Before each physics step.
  void apply(world::PhysicsWorld& world) const;

  bool active() const { return body_.has_value(); }
  world::BodyId body() const { return body_.value_or(-1); }
  const Vec3& target_W() const { return target_W_; }
  /// Where the grabbed point is now.
  Vec3 grabbed_point_W(const world::PhysicsWorld& world) const;

 private:
  std::optional<world::BodyId> body_;
  Vec3 p_BG_ = Vec3::Zero();
  Vec3 plane_point_W_ = Vec3::Zero();
  Vec3 plane_normal_W_ = Vec3::UnitX();
  Vec3 target_W_ = Vec3::Zero();
};

}  // namespace periskin::viewer
