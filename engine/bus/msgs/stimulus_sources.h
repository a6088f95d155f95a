// Topic stimulus/<instance>/sources (publishers: stimulus plugins whose stimulus is not a
// world object, e.g. double_touch, where the robot's own fingertip is the stimulus):
// points that a skin should sense as stimuli, with their state after the step.
//
// Frames: world W. For each source: p_W its centre (m), v_W its velocity (m/s), radius_m
// the radius of the sphere it stands for (the fingertip pad), body the world body that
// carries it ("<robot>/<link>", so that a skin can ignore contacts with it or use them as
// touch), robot/frame/p_FS the same point as a point S fixed in a robot frame F.
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct StimulusSource {
  std::string name;
  std::string body;
  std::string robot;
  std::string frame;
  Eigen::Vector3d p_FS = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StimulusSource, name, body, robot, frame, p_FS, p_W, v_W,
                                   radius_m)

struct StimulusSources {
  static constexpr const char* kType = "periskin.msgs.StimulusSources";
  std::vector<StimulusSource> sources;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(StimulusSources, sources)

}  // namespace periskin::msgs
