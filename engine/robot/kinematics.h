// Kinematics: forward kinematics and point Jacobians of a RobotModel in its root body R,
// in Eigen.
//
// Degrees of freedom: one per movable (revolute, continuous, prismatic) joint, in the order
// of RobotModel::joints (depth first from the root, siblings in file order). q in rad or m.
#pragma once

#include <Eigen/Core>

#include <map>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/robot/robot_model.h"

namespace periskin::robot {

class Kinematics {
 public:
  explicit Kinematics(const RobotModel& model);

  int num_dofs() const { return static_cast<int>(dof_names_.size()); }
  /// URDF joint names of the dofs, depth first from the root.
  const std::vector<std::string>& dof_names() const { return dof_names_; }
  /// Throws core::InputError naming the joint when it is not a dof of this robot.
  int dof_index(const std::string& joint_name) const;
  /// Index in RobotModel::joints of dof i.
  int dof_joint(int dof) const { return dof_joint_[dof]; }
  /// Position limits; -inf/+inf for continuous joints.
  Eigen::VectorXd dof_lower() const { return lower_; }
  Eigen::VectorXd dof_upper() const { return upper_; }
  /// q = 0 (which may lie outside the limits, e.g. the official iCub's elbows).
  Eigen::VectorXd zero_configuration() const { return Eigen::VectorXd::Zero(num_dofs()); }
  /// q clamped into the position limits.
  Eigen::VectorXd clamp_to_limits(const Eigen::VectorXd& q) const;
  /// q from joint values by URDF name (others 0). Throws core::InputError for unknown names.
  Eigen::VectorXd configuration(const std::map<std::string, double>& by_name) const;

  /// Any body or merged frame.
  bool has_frame(const std::string& name) const { return frames_.count(name) > 0; }
  /// All body and frame names, sorted.
  std::vector<std::string> frame_names() const;
  /// X_RF: frame F (body or merged frame) in the root body R. Throws core::InputError for an
  /// unknown frame or a q of the wrong size.
  Pose frame_pose(const Eigen::VectorXd& q, const std::string& frame) const;
  /// X_RB of every body (index as RobotModel::links).
  std::vector<Pose> body_poses(const Eigen::VectorXd& q) const;
  /// J (3 x num_dofs) = d p_RP / dq of the point P fixed in frame F at p_FP, in R.
  Eigen::MatrixXd point_jacobian(const Eigen::VectorXd& q, const std::string& frame,
                                 const Vec3& p_FP) const;
  /// J (6 x num_dofs) of frame F in R: rows 0-2 map q' to F's angular velocity w_RF, rows
  /// 3-5 to the velocity of F's origin, both expressed in R.
  Eigen::MatrixXd frame_jacobian(const Eigen::VectorXd& q, const std::string& frame) const;
  /// The same for a point fixed in body `body` at p_BP, given body_poses(q).
  Eigen::MatrixXd point_jacobian(const std::vector<Pose>& X_RB, int body, const Vec3& p_BP) const;

  /// The body that frame `name` is fixed in, and its pose there.
  int frame_body(const std::string& name) const;
  const Pose& frame_in_body(const std::string& name) const;

 private:
  struct FrameRef {
    int body = 0;
    Pose X_BF = Pose::Identity();
  };
  struct BodyJoint {
    int parent = -1;   // parent body, -1 for the root
    int dof = -1;      // -1 for a fixed joint
    int type = 0;      // JointType
    Pose X_PJ = Pose::Identity();
    Vec3 axis = Vec3::UnitX();
  };
  void check_q(const Eigen::VectorXd& q) const;
  const FrameRef& frame_ref(const std::string& name) const;

  std::vector<std::string> dof_names_;
  std::vector<int> dof_joint_;
  std::map<std::string, int> dof_by_name_;
  Eigen::VectorXd lower_, upper_;
  std::vector<BodyJoint> bodies_;  // per body: how it hangs on its parent
  std::map<std::string, FrameRef> frames_;
  std::string model_name_;
};

}  // namespace periskin::robot
