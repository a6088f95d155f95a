// PhysicsWorld: the Bullet multibody world that owns every body of a simulation.
//
// One step advances the world by PhysicsSpec::time_step in `substeps` equal Bullet steps
// (btMultiBodyDynamicsWorld, sequential-impulse multibody solver, double precision).
// Bodies are world objects (rigid bodies: dynamic, static or kinematic) and, once robots are
// loaded, robot links; each has a stable BodyId.
//
// Phases: PreStep plugins get a non-const PhysicsWorld& (edits: poses of kinematic bodies,
// velocities, forces, spawning and removing objects); PostStep plugins get a const
// PhysicsWorld& which is the read-only snapshot of the state after the step (poses X_WB,
// velocities, contacts, ray casts). Bullet types never appear in this header.
//
// Kinematic bodies move along their commanded twist (set_velocity) or to the pose given by
// set_pose, interpolated over the substeps so that contacts see the right velocity.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/world/world_spec.h"

class btMultiBodyDynamicsWorld;
class btCollisionObject;

namespace periskin::robot {
class SimRobot;
}

namespace periskin::world {

using BodyId = int;

enum class BodyKind { kObject, kRobotLink };

struct BodyInfo {
  BodyId id = -1;
  std::string name;  ///< object name, or "<robot>/<link>"
  BodyKind kind = BodyKind::kObject;
  Motion motion = Motion::kDynamic;
  ShapeSpec shape;  ///< objects; robot links that are stimulus sources
  Pose X_BS = Pose::Identity();  ///< pose of `shape` in the body frame B
  Eigen::Vector4d rgba{0.7, 0.7, 0.7, 1.0};
  bool stimulus = false;
  std::string robot;  ///< robot links only
  std::string link;
  int link_index = -1;  ///< index in the robot's RobotModel::links
};

/// A contact point after a step: p_W on body b, n_W from b towards a, depth >= 0 (m).
struct ContactPoint {
  BodyId a = -1;
  BodyId b = -1;
  Vec3 p_W = Vec3::Zero();
  Vec3 n_W = Vec3::UnitZ();
  double depth = 0.0;
  double impulse = 0.0;  ///< normal impulse of the last substep (N s)
};

struct RayHit {
  bool hit = false;
  BodyId body = -1;
  double distance = 0.0;  ///< m along the ray from its start
  Vec3 p_W = Vec3::Zero();
  Vec3 n_W = Vec3::Zero();
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsSpec& spec);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // --- clock ---
  int64_t step_count() const { return step_count_; }
  double time() const { return static_cast<double>(step_count_) * spec_.time_step; }
  double time_step() const { return spec_.time_step; }
  const PhysicsSpec& spec() const { return spec_; }

  /// Advances by one time step and refreshes the contact list.
  void step();
  /// Advances the clock by one time step without physics (real-robot mode): nothing moves
  /// unless a plugin moves it; the contact list is empty.
  void advance_clock();

  // --- bodies (read) ---
  std::vector<BodyId> body_ids() const;  ///< ascending
  bool exists(BodyId id) const;
  const BodyInfo& info(BodyId id) const;  ///< throws core::Error for an unknown id
  std::optional<BodyId> find(const std::string& name) const;
  Pose pose(BodyId id) const;  ///< X_WB
  Vec3 linear_velocity(BodyId id) const;   ///< v_WB of the body origin
  Vec3 angular_velocity(BodyId id) const;  ///< w_WB
  const std::vector<ContactPoint>& contacts() const { return contacts_; }
  /// Closest hit of the segment from -> to (Bullet rayTest), optionally ignoring one body.
  RayHit ray_cast(const Vec3& from, const Vec3& to, BodyId ignore = -1) const;

  // --- bodies (edit: PreStep only) ---
  BodyId add_object(const ObjectSpec& spec);  ///< throws core::InputError for a taken name
  void remove_body(BodyId id);
  /// Dynamic: teleports (velocity kept). Kinematic: moves there during the next step.
  void set_pose(BodyId id, const Pose& X_WB);
  /// Dynamic: sets the velocity. Kinematic: sets the commanded twist it moves along.
  void set_velocity(BodyId id, const Vec3& v_WB, const Vec3& w_WB);
  /// Applies a force at a world point during the next step (N).
  void apply_force(BodyId id, const Vec3& f_W, const Vec3& p_W);

  // --- robots ---
  /// Loads the URDF (package:// and model:// through `model_paths`, then
  /// $PERISKIN_MODEL_PATH and $ROS_PACKAGE_PATH), builds it as a btMultiBody and registers
  /// every link with collision geometry as a body "<robot>/<link>". Throws
  /// core::InputError for a bad model or joint names.
  robot::SimRobot& add_robot(const RobotSpec& spec,
                             const std::vector<std::filesystem::path>& model_paths = {});
  bool has_robot(const std::string& name) const;
  std::vector<std::string> robot_names() const;  ///< in the order they were added
  /// Throws core::InputError naming the robot and the robots there are.
  robot::SimRobot& robot(const std::string& name);
  const robot::SimRobot& robot(const std::string& name) const;
  /// X_WF of a frame (link or merged frame) of a robot.
  Pose frame_pose(const std::string& robot, const std::string& frame) const;
  /// Velocity of a point P fixed in frame F of a robot, p_FP in F: v_WP (m/s, in W).
  /// Fixed-base robots (a floating base's own motion is not included).
  Vec3 point_velocity(const std::string& robot, const std::string& frame, const Vec3& p_FP) const;

  // --- engine-internal extension points ---
  btMultiBodyDynamicsWorld& bullet_world();
  /// Registers a collision object created elsewhere (a robot link) as a body.
  BodyId register_body(btCollisionObject* object, BodyInfo info);
  std::optional<BodyId> body_of(const btCollisionObject* object) const;

 private:
  struct Impl;
  PhysicsSpec spec_;
  int64_t step_count_ = 0;
  std::vector<ContactPoint> contacts_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin::world
