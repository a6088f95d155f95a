// Topic controller/<instance>/state (publisher: the controller plugin, every tick, one
// message per controlled chain): what the avoidance/reaching controller is doing.
//
// Frames: world W. p_W is the controlled point P (eq. 6 of Roncone et al. 2016: the
// activation-weighted mean of the above-threshold taxel positions) now, n_W the weighted mean
// normal N (unit) as it was at the last event (the direction frozen for the command), v_W the commanded Cartesian velocity of P (m/s) and v_achieved_W the
// velocity J q' that the joint command gives P (after joint-limit and speed handling).
// mode: "idle" (holding), "active" (moving P), "home" (returning to the home posture),
// "stopped" (P at the edge of the workspace sphere). distance_from_home_m: |P - P_home|.
#pragma once

#include <string>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct ControllerState {
  static constexpr const char* kType = "periskin.msgs.ControllerState";
  std::string chain;       ///< the controlled chain (its skin parts joined by '+')
  std::string behaviour;   ///< "avoid", "reach" or "off"
  std::string mode;        ///< "idle", "active", "home", "stopped"
  bool active = false;     ///< P is being moved by an activation command
  std::string part;        ///< skin part of the last command ("" before the first)
  std::string frame;       ///< its attachment frame F
  double activation = 0.0; ///< max activation of the last command's taxels
  int taxels = 0;          ///< taxels above threshold in the last command
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_achieved_W = Eigen::Vector3d::Zero();
  double distance_from_home_m = 0.0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(ControllerState, chain, behaviour, mode, active, part, frame,
                                   activation, taxels, p_W, n_W, v_W, v_achieved_W,
                                   distance_from_home_m)

}  // namespace periskin::msgs
