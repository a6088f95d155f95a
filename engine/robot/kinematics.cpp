// Forward kinematics over the body tree (parents precede children) and geometric point
// Jacobians.
#include "engine/robot/kinematics.h"

#include <limits>

#include "engine/core/error.h"

namespace periskin::robot {

Kinematics::Kinematics(const RobotModel& model) : model_name_(model.urdf_file.string()) {
  bodies_.resize(model.links.size());
  std::vector<double> lower, upper;
  for (std::size_t k = 0; k < model.joints.size(); ++k) {
    const Joint& j = model.joints[k];
    BodyJoint& b = bodies_[j.child_link];
    b.parent = j.parent_link;
    b.type = static_cast<int>(j.type);
    b.X_PJ = j.X_PJ;
    b.axis = j.axis;
    if (j.is_movable()) {
      b.dof = static_cast<int>(dof_names_.size());
      dof_by_name_[j.name] = b.dof;
      dof_names_.push_back(j.name);
      dof_joint_.push_back(static_cast<int>(k));
      const double inf = std::numeric_limits<double>::infinity();
      lower.push_back(j.limits.has_position_limits ? j.limits.lower : -inf);
      upper.push_back(j.limits.has_position_limits ? j.limits.upper : inf);
    }
  }
  lower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  upper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    frames_[model.links[i].name] = {static_cast<int>(i), Pose::Identity()};
  }
  for (const Frame& f : model.frames) frames_[f.name] = {f.body_index, f.X_BF};
}

int Kinematics::dof_index(const std::string& joint_name) const {
  auto it = dof_by_name_.find(joint_name);
  if (it == dof_by_name_.end()) {
    throw core::InputError(model_name_ + ": no movable joint named '" + joint_name + "'");
  }
  return it->second;
}

Eigen::VectorXd Kinematics::clamp_to_limits(const Eigen::VectorXd& q) const {
  check_q(q);
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

Eigen::VectorXd Kinematics::configuration(const std::map<std::string, double>& by_name) const {
  Eigen::VectorXd q = zero_configuration();
  for (const auto& [name, value] : by_name) q[dof_index(name)] = value;
  return q;
}

std::vector<std::string> Kinematics::frame_names() const {
  std::vector<std::string> names;
  for (const auto& [name, ref] : frames_) names.push_back(name);
  return names;
}

void Kinematics::check_q(const Eigen::VectorXd& q) const {
  if (q.size() != num_dofs()) {
    throw core::InputError(model_name_ + ": joint vector has " + std::to_string(q.size()) +
                           " entries, the robot has " + std::to_string(num_dofs()) + " dofs");
  }
}

const Kinematics::FrameRef& Kinematics::frame_ref(const std::string& name) const {
  auto it = frames_.find(name);
  if (it == frames_.end()) {
    throw core::InputError(model_name_ + ": no link or frame named '" + name + "'");
  }
  return it->second;
}

int Kinematics::frame_body(const std::string& name) const { return frame_ref(name).body; }
const Pose& Kinematics::frame_in_body(const std::string& name) const { return frame_ref(name).X_BF; }

std::vector<Pose> Kinematics::body_poses(const Eigen::VectorXd& q) const {
  check_q(q);
  std::vector<Pose> X_RB(bodies_.size(), Pose::Identity());
  for (std::size_t i = 1; i < bodies_.size(); ++i) {
    const BodyJoint& b = bodies_[i];
    Pose X_JC = Pose::Identity();  // joint motion: child frame in the joint frame
    if (b.dof >= 0) {
      const double qi = q[b.dof];
      if (b.type == static_cast<int>(JointType::kPrismatic)) {
        X_JC.translation() = b.axis * qi;
      } else {
        X_JC.linear() = Eigen::AngleAxisd(qi, b.axis).toRotationMatrix();
      }
    }
    X_RB[i] = X_RB[b.parent] * b.X_PJ * X_JC;
  }
  return X_RB;
}

Pose Kinematics::frame_pose(const Eigen::VectorXd& q, const std::string& frame) const {
  const FrameRef& f = frame_ref(frame);
  return body_poses(q)[f.body] * f.X_BF;
}

Eigen::MatrixXd Kinematics::point_jacobian(const Eigen::VectorXd& q, const std::string& frame,
                                           const Vec3& p_FP) const {
  const FrameRef& f = frame_ref(frame);
  return point_jacobian(body_poses(q), f.body, f.X_BF * p_FP);
}

Eigen::MatrixXd Kinematics::frame_jacobian(const Eigen::VectorXd& q, const std::string& frame) const {
  const FrameRef& f = frame_ref(frame);
  const std::vector<Pose> X_RB = body_poses(q);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, num_dofs());
  J.bottomRows(3) = point_jacobian(X_RB, f.body, f.X_BF.translation());
  for (int i = f.body; i > 0; i = bodies_[i].parent) {
    const BodyJoint& b = bodies_[i];
    if (b.dof >= 0 && b.type != static_cast<int>(JointType::kPrismatic)) {
      J.block<3, 1>(0, b.dof) = X_RB[i].linear() * b.axis;
    }
  }
  return J;
}

Eigen::MatrixXd Kinematics::point_jacobian(const std::vector<Pose>& X_RB, int body,
                                           const Vec3& p_BP) const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(3, num_dofs());
  const Vec3 p_RP = X_RB[body] * p_BP;
  // Every movable joint between the root and the body moves P.
  for (int i = body; i > 0; i = bodies_[i].parent) {
    const BodyJoint& b = bodies_[i];
    if (b.dof < 0) continue;
    // The child frame's origin is on the joint axis; the axis is fixed in it.
    const Vec3 axis_R = X_RB[i].linear() * b.axis;
    if (b.type == static_cast<int>(JointType::kPrismatic)) {
      J.col(b.dof) = axis_R;
    } else {
      J.col(b.dof) = axis_R.cross(p_RP - X_RB[i].translation());
    }
  }
  return J;
}

}  // namespace periskin::robot
