// Topic pps/<part>/activations (publisher: the PPS learner plugin; on a real robot the same
// learner behind the YARP adapter): the peripersonal-space activation of every
// representative taxel of one skin part, at the learner's rate.
//
// Frames: the part's skin is attached to frame F (`frame`, a link or named frame of robot
// `robot`, or a world object when `robot` is empty). p_F and n_F are each representative
// taxel's position (m) and outward unit normal in F, so a consumer (the controller, eq. 6 of
// the paper) computes the activation-weighted point and normal without knowing the layout.
// activation is in [0, 1]; 0 = silent (no stimulus in the receptive field, or receding).
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct TaxelActivations {
  static constexpr const char* kType = "periskin.msgs.TaxelActivations";
  std::string part;   ///< skin part name, e.g. "left_forearm"
  std::string robot;  ///< robot the part is on ("" for a world object)
  std::string frame;  ///< attachment frame F
  std::vector<int> taxel_ids;  ///< representative taxel ids
  std::vector<double> activation;
  std::vector<Eigen::Vector3d> p_F;
  std::vector<Eigen::Vector3d> n_F;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(TaxelActivations, part, robot, frame, taxel_ids, activation,
                                   p_F, n_F)

}  // namespace periskin::msgs
