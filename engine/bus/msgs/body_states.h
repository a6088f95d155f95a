// Topic world/bodies (publisher: plugin ground_truth): the ground-truth state of bodies.
//
// Frames: every pose and velocity is in the world frame W. For body B: p_WB position of
// its origin, q_WB orientation [w, x, y, z], v_WB linear velocity of its origin, w_WB angular
// velocity, all SI (m, m/s, rad/s).
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct BodyState {
  std::string name;  ///< object name, or "<robot>/<link>" for robot links
  int id = -1;       ///< world body id (stable for the run)
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BodyState, name, id, p_WB, q_WB, v_WB, w_WB)

struct BodyStates {
  static constexpr const char* kType = "periskin.msgs.BodyStates";
  std::vector<BodyState> bodies;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(BodyStates, bodies)

}  // namespace periskin::msgs
