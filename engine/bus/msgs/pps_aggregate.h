// Topic pps/<part>/aggregate (publisher: the PPS learner plugin): the per-part summary of the
// representatives' activations that a controller needs (the original pps_events_aggreg).
//
// Frames: F = the part's attachment frame (`frame` of robot `robot`, or a world object when
// `robot` is empty), as in msgs::TaxelActivations. Over the representatives whose activation
// exceeds `threshold`:
//   active          false when none does (the vectors are then zero)
//   p_F             activation-weighted mean taxel position, m
//   n_F             normalised activation-weighted mean outward normal (unit; rotated)
//   max_activation  the largest activation of the part (also when below the threshold), 0..1
//   num_active      how many exceeded the threshold
#pragma once

#include <string>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct PpsAggregate {
  static constexpr const char* kType = "periskin.msgs.PpsAggregate";
  std::string part;
  std::string robot;
  std::string frame;
  bool active = false;
  Eigen::Vector3d p_F = Eigen::Vector3d::Zero();
  Eigen::Vector3d n_F = Eigen::Vector3d::Zero();
  double max_activation = 0.0;
  int num_active = 0;
  double threshold = 0.0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PpsAggregate, part, robot, frame, active, p_F, n_F,
                                   max_activation, num_active, threshold)

}  // namespace periskin::msgs
