// Topic robot/<name>/joints (publisher: plugin ground_truth; on a real robot the YARP
// adapter): the joint state of one robot. Units: rad (revolute) or m (prismatic), rad/s or
// m/s, N m or N. Order: the robot's dof order (engine/robot/kinematics.h), names given.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace periskin::msgs {

struct JointStates {
  static constexpr const char* kType = "periskin.msgs.JointStates";
  std::string robot;
  std::vector<std::string> names;
  std::vector<double> q;
  std::vector<double> v;
  std::vector<double> tau;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(JointStates, robot, names, q, v, tau)

}  // namespace periskin::msgs
