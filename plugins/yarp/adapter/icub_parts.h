// The iCub's joint parts (the control boards behind /icub/<part>/state:o and
// /icub/<part>/command:i) and its skin parts (/icub/skin/<part>_comp, the skinDynLib enums
// used in skin_events:o and pps_events_aggreg:o), mapped onto a SimRobot's dofs.
//
// Joint order per part is the iCub motor order: torso = torso_pitch, torso_roll, torso_yaw
// (reversed with respect to iKin); each arm = 16 joints, the first 7 the arm chain
// (shoulder pitch/roll/yaw, elbow, wrist prosup/pitch/yaw) and 9 hand joints; head = neck
// pitch/roll/yaw, eyes tilt, version, vergence. iCub joints the robot model lacks read 0 and
// ignore commands. The eyes are the two URDF eye joints: version = (l + r)/2, vergence = l - r.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/robot/sim_robot.h"

namespace periskin::yarp {

/// The iCub joint part names: torso, left_arm, right_arm, head.
const std::vector<std::string>& icub_joint_parts();
/// The iCub joint names of a part in motor order; throws core::InputError for an unknown part.
const std::vector<std::string>& icub_part_joints(const std::string& part);

/// One joint part of an iCub-like SimRobot: encoders out (degrees), commands in.
class IcubJointPart {
 public:
  /// Throws core::InputError when the part is unknown or the robot has none of its joints.
  IcubJointPart(const std::string& part, const robot::SimRobot& robot);
  const std::string& part() const { return part_; }
  std::size_t size() const { return dof_.size(); }
  /// How many of the part's joints the robot has.
  std::size_t mapped() const;
  /// The part's encoders in degrees, from robot dof values q (rad).
  std::vector<double> to_degrees(const Eigen::VectorXd& q) const;
  /// Writes encoders (degrees, first n joints of the part) into q (rad). Extra values are
  /// ignored; joints the robot lacks are skipped.
  void from_degrees(const std::vector<double>& deg, Eigen::VectorXd& q) const;
  /// The robot's dof behind joint j of the part (-1 none; the eyes' version/vergence use
  /// both eye dofs, see the header comment).
  int dof(std::size_t j) const { return dof_[j]; }

 private:
  std::string part_;
  std::vector<int> dof_;
  int left_eye_ = -1, right_eye_ = -1;  // head only
};

/// A skin part: the iCub port name (left_forearm), the skinDynLib names and enums.
struct IcubSkinPart {
  std::string port_name;  ///< as in /icub/skin/<port_name>_comp: left_forearm, torso, ...
  std::string short_name; ///< skinDynLib SkinPart name: l_forearm, ..., torso
  int skin_part = 0;      ///< skinDynLib SkinPart enum: 1 l_hand ... 7 torso (chest)
  int body_part = 0;      ///< BodyPart: 1 torso, 2 head, 3 left_arm, 4 right_arm
  int link = 0;           ///< link number in the body part's chain (iKin)
};
/// By any of its names (left_forearm, l_forearm, chest/torso); nullopt when unknown.
std::optional<IcubSkinPart> find_skin_part(const std::string& name);
std::optional<IcubSkinPart> find_skin_part(int skin_part_enum);
/// The names find_skin_part accepts, for error messages.
std::string skin_part_names();

}  // namespace periskin::yarp
