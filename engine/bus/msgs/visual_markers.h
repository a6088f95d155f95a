// Topic vision/<instance>/markers (publishers: plugins marker_tracker and object_tracker):
// colour markers or moving objects found in a stereo pair of eye-camera images, triangulated
// and filtered.
//
// Per marker: the blob in each image (pixel centroid u, v in the continuous image
// coordinates of msgs::Image, and its area in pixels; visible = area >= the tracker's
// minimum), and, when both images see it, the triangulated point: p_W (world), p_R (robot
// root frame R), ray_gap_m (distance between the two viewing rays, m: a consistency check).
// filtered: the tracker's constant-velocity Kalman filter has a state (it had at least one
// triangulated measurement and has not lost the target); then p_R_filtered, v_R (m, m/s, in
// R) and the same in W (p_W_filtered, v_W).
// image_step: the physics step of the images used; t: their time (s).
#pragma once

#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct VisualMarker {
  std::string name;
  bool visible_left = false, visible_right = false;
  double u_left = 0, v_left = 0, area_left = 0;
  double u_right = 0, v_right = 0, area_right = 0;
  bool triangulated = false;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_R = Eigen::Vector3d::Zero();
  double ray_gap_m = 0;
  bool filtered = false;
  Eigen::Vector3d p_R_filtered = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_R = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_W_filtered = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(VisualMarker, name, visible_left, visible_right, u_left, v_left,
                                   area_left, u_right, v_right, area_right, triangulated, p_W,
                                   p_R, ray_gap_m, filtered, p_R_filtered, v_R, p_W_filtered, v_W)

struct VisualMarkers {
  static constexpr const char* kType = "periskin.msgs.VisualMarkers";
  std::string robot;
  long long image_step = 0;
  double t = 0;
  std::vector<VisualMarker> markers;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(VisualMarkers, robot, image_step, t, markers)

}  // namespace periskin::msgs
