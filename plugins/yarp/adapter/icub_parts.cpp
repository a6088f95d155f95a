#include "plugins/yarp/adapter/icub_parts.h"

#include <cmath>
#include <map>

#include "engine/core/error.h"

namespace periskin::yarp {
namespace {

std::vector<std::string> arm(const std::string& s) {
  return {s + "shoulder_pitch", s + "shoulder_roll", s + "shoulder_yaw", s + "elbow",
          s + "wrist_prosup", s + "wrist_pitch", s + "wrist_yaw", s + "hand_finger",
          s + "thumb_oppose", s + "thumb_proximal", s + "thumb_distal", s + "index_proximal",
          s + "index_distal", s + "middle_proximal", s + "middle_distal", s + "pinky"};
}

const std::map<std::string, std::vector<std::string>>& table() {
  static const std::map<std::string, std::vector<std::string>> t = {
      {"torso", {"torso_pitch", "torso_roll", "torso_yaw"}},
      {"left_arm", arm("l_")},
      {"right_arm", arm("r_")},
      {"head", {"neck_pitch", "neck_roll", "neck_yaw", "eyes_tilt", "eyes_version", "eyes_vergence"}},
  };
  return t;
}

int find_dof(const robot::SimRobot& r, const std::string& name) {
  const auto& names = r.kinematics().dof_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return -1;
}

constexpr double kDeg = 180.0 / M_PI;

const std::vector<IcubSkinPart>& skin_table() {
  static const std::vector<IcubSkinPart> t = {
      {"left_hand", "l_hand", 1, 3, 6},      {"left_forearm", "l_forearm", 2, 3, 4},
      {"left_upper_arm", "l_upper_arm", 3, 3, 2}, {"right_hand", "r_hand", 4, 4, 6},
      {"right_forearm", "r_forearm", 5, 4, 4},    {"right_upper_arm", "r_upper_arm", 6, 4, 2},
      {"torso", "torso", 7, 1, 2},
  };
  return t;
}

}  // namespace

const std::vector<std::string>& icub_joint_parts() {
  static const std::vector<std::string> p = {"torso", "left_arm", "right_arm", "head"};
  return p;
}

const std::vector<std::string>& icub_part_joints(const std::string& part) {
  auto it = table().find(part);
  if (it == table().end()) {
    throw core::InputError("unknown iCub joint part '" + part +
                           "' (expected torso, left_arm, right_arm or head)");
  }
  return it->second;
}

IcubJointPart::IcubJointPart(const std::string& part, const robot::SimRobot& robot) : part_(part) {
  for (const auto& j : icub_part_joints(part)) dof_.push_back(find_dof(robot, j));
  if (part == "head") {
    left_eye_ = find_dof(robot, "l_eye_pan_joint");
    right_eye_ = find_dof(robot, "r_eye_pan_joint");
    if (left_eye_ < 0) left_eye_ = find_dof(robot, "l_eye_pan");
    if (right_eye_ < 0) right_eye_ = find_dof(robot, "r_eye_pan");
  }
  if (mapped() == 0) {
    throw core::InputError("robot '" + robot.name() + "' has none of the joints of iCub part '" +
                           part + "' (" + icub_part_joints(part).front() + ", ...)");
  }
}

std::size_t IcubJointPart::mapped() const {
  std::size_t n = 0;
  for (int d : dof_) n += d >= 0;
  if (left_eye_ >= 0 && right_eye_ >= 0) n += 2;
  return n;
}

std::vector<double> IcubJointPart::to_degrees(const Eigen::VectorXd& q) const {
  std::vector<double> deg(dof_.size(), 0.0);
  for (std::size_t j = 0; j < dof_.size(); ++j) {
    if (dof_[j] >= 0) deg[j] = q[dof_[j]] * kDeg;
  }
  if (left_eye_ >= 0 && right_eye_ >= 0 && dof_.size() == 6) {
    deg[4] = 0.5 * (q[left_eye_] + q[right_eye_]) * kDeg;
    deg[5] = (q[left_eye_] - q[right_eye_]) * kDeg;
  }
  return deg;
}

void IcubJointPart::from_degrees(const std::vector<double>& deg, Eigen::VectorXd& q) const {
  const std::size_t n = std::min(deg.size(), dof_.size());
  for (std::size_t j = 0; j < n; ++j) {
    if (dof_[j] >= 0 && std::isfinite(deg[j])) q[dof_[j]] = deg[j] / kDeg;
  }
  if (left_eye_ >= 0 && right_eye_ >= 0 && n == 6 && std::isfinite(deg[4]) && std::isfinite(deg[5])) {
    q[left_eye_] = (deg[4] + 0.5 * deg[5]) / kDeg;
    q[right_eye_] = (deg[4] - 0.5 * deg[5]) / kDeg;
  }
}

std::optional<IcubSkinPart> find_skin_part(const std::string& name) {
  for (const auto& p : skin_table()) {
    if (name == p.port_name || name == p.short_name) return p;
  }
  if (name == "chest") return skin_table().back();
  return std::nullopt;
}

std::optional<IcubSkinPart> find_skin_part(int e) {
  for (const auto& p : skin_table()) {
    if (p.skin_part == e) return p;
  }
  return std::nullopt;
}

std::string skin_part_names() {
  std::string s;
  for (const auto& p : skin_table()) s += (s.empty() ? "" : ", ") + p.port_name + "/" + p.short_name;
  return s;
}

}  // namespace periskin::yarp
