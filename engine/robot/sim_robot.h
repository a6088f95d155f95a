// SimRobot: a RobotModel built into a Bullet btMultiBody inside a btMultiBodyDynamicsWorld,
// with joint limits, locked joints, per-joint position/velocity control (Bullet joint
// motors or PD torques), collision shapes per link, and world poses of links and frames.
//
// Bullet stays behind a pimpl: the public surface is Eigen and periskin types, plus the
// forward-declared world (passed in by the physics wrapper) and collision objects (for
// mapping contacts back to links).
//
// Stepping: call pre_step(dt) before every btMultiBodyDynamicsWorld::stepSimulation (one
// internal step of dt); it applies PD torques, joint damping and motor torque limits.
// The world must outlive the SimRobot; the destructor removes the robot from the world.
#pragma once

#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/frames.h"
#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"

class btMultiBodyDynamicsWorld;
class btCollisionObject;
class btMultiBody;

namespace periskin::robot {

/// How joint targets are followed.
enum class ControlMode {
  kMotor,     // Bullet btMultiBodyJointMotor constraints (implicit, stiff)
  kPdTorque,  // explicit PD joint torques (+ gravity compensation), like a torque-controlled robot
};

struct SimRobotOptions {
  std::string name;                           // robot name (contact reports); default: model name
  std::optional<bool> fixed_base;             // default: model.fixed_to_world, else floating
  std::optional<Pose> X_WR;                   // root pose in the world; default model.X_WR
  std::map<std::string, double> initial_positions;  // by joint name; others q = 0, clamped to limits
  /// Joints made rigid at their initial position (e.g. the legs of the official iCub). Joints
  /// whose limits are equal (lower == upper) are always locked.
  std::vector<std::string> locked_joints;

  ControlMode control_mode = ControlMode::kMotor;
  double time_step = 0.001;                   // s, until pre_step() says otherwise
  // Motors: per step the constraint asks for velocity kp * (q* - q) / dt + kd * (v* - v) + v.
  double motor_position_gain = 0.1;
  double motor_velocity_gain = 1.0;
  /// Torque (N m or N) for joints without a URDF effort, or whose effort is above this.
  double max_joint_torque = 1000.0;
  /// Speed cap (rad/s or m/s) of position control for joints without a usable URDF velocity.
  double max_joint_speed = 10.0;
  // PD torques: kp = M_ii w^2, kd = 2 zeta M_ii w with M_ii the joint's inertia at the start
  // (composite body about its axis); per-joint overrides by name.
  double pd_bandwidth_hz = 10.0;
  double pd_damping_ratio = 1.0;
  std::map<std::string, std::pair<double, double>> pd_gains;  // joint -> (kp, kd)
  bool gravity_compensation = true;          // PD mode: add the model's gravity torques

  // Collisions.
  bool self_collision = false;
  /// With self_collision on, pairs of links at most this many movable joints apart never
  /// collide (1: only parent-child; the official iCub needs 3).
  int self_collision_min_joint_distance = 1;
  std::vector<std::pair<std::string, std::string>> disabled_collision_pairs;  // by link name
  /// With self_collision on and this list non-empty, only these link pairs (by name) collide
  /// with each other (e.g. a fingertip and the forearm it touches in double-touch).
  std::vector<std::pair<std::string, std::string>> self_collision_pairs;
  double collision_margin = 0.001;           // m; set before any AABB is computed
  int max_hull_vertices = 128;               // meshes with more distinct vertices are simplified
  double friction = 0.8;

  // Clamps for placeholder inertias.
  double min_link_mass = 0.01;               // kg
  double min_link_inertia = 1e-6;            // kg m^2, per principal moment
};

/// A link of a SimRobot as seen from a Bullet collision object.
struct LinkRef {
  const class SimRobot* robot = nullptr;
  int link = -1;                              // index in RobotModel::links
  const std::string* link_name = nullptr;
};

class SimRobot {
 public:
  /// Builds `model` into `world` (copies what it needs from the model). Throws
  /// core::InputError for unknown locked/initial joint names or a floating base without mass.
  SimRobot(const RobotModel& model, btMultiBodyDynamicsWorld& world, SimRobotOptions options = {});
  ~SimRobot();
  SimRobot(const SimRobot&) = delete;
  SimRobot& operator=(const SimRobot&) = delete;

  const std::string& name() const;
  const RobotModel& model() const;
  const Kinematics& kinematics() const;
  int num_dofs() const;                       // as Kinematics (locked joints included)
  bool is_locked(int dof) const;

  // Control. Targets of locked joints are ignored by the vector setters and rejected
  // (core::InputError) by the single-joint ones.
  void set_control_mode(ControlMode mode);
  ControlMode control_mode() const;
  void set_position_target(int dof, double q);
  void set_velocity_target(int dof, double v);
  void set_position_targets(const Eigen::VectorXd& q);
  void set_velocity_targets(const Eigen::VectorXd& v);
  /// PD gains of one joint (PD mode).
  void set_pd_gains(int dof, double kp, double kd);
  std::pair<double, double> pd_gains(int dof) const;
  /// The velocity target of every dof (0 for dofs in position mode or locked), in dof
  /// order: what the controllers commanded (read by the YARP adapter in real-robot mode).
  Eigen::VectorXd velocity_targets() const;
  /// Teleports the joints (velocities zero) and makes the positions the targets.
  void reset_joint_positions(const Eigen::VectorXd& q);

  /// Call before each physics step of dt seconds.
  void pre_step(double dt);

  // State.
  Eigen::VectorXd joint_positions() const;
  Eigen::VectorXd joint_velocities() const;
  /// Torques applied by the controller in the last step (PD mode) or by the motors.
  Eigen::VectorXd joint_torques() const;
  Pose root_pose() const;                      // X_WR
  std::vector<Pose> link_poses() const;        // X_WL per RobotModel::links entry
  Pose link_pose(int link) const;
  Pose frame_pose(const std::string& frame) const;  // X_WF of any link or merged frame

  // Collision objects (nullptr for links without collision geometry).
  const btCollisionObject* collision_object(int link) const;
  /// The robot and link owning `object`, if it is a link of any SimRobot.
  static std::optional<LinkRef> find_link(const btCollisionObject* object);
  btMultiBody* multibody();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin::robot
