// Stereo input of the vision plugins: the newest synchronized pair of eye-camera images
// (msgs::Image from the camera plugin) and the triangulation of one image point per eye.
//
// A pair is the left and right colour image of one camera-plugin call: same frame_index,
// different optical centres. Frames: X_WC of each image (optical: +z forward, +x right, +y
// down), X_WR = X_WC X_RC^-1 the robot root in the world at the time of the images.
// Triangulation: the midpoint of the shortest segment between the two viewing rays of an
// ideal pinhole (the renderer applies no distortion); ray_gap_m is that segment's length.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "engine/bus/bus.h"
#include "engine/bus/msgs/image.h"
#include "engine/core/frames.h"

namespace periskin::plugins::vision {

struct StereoPair {
  std::shared_ptr<const msgs::Image> left, right;
  double t = 0.0;          ///< publication time of the images, s
  std::int64_t step = 0;   ///< physics step of the publication
};

/// Subscribes to <prefix>/<left>/image and <prefix>/<right>/image.
class StereoPairInput {
 public:
  StereoPairInput() = default;
  StereoPairInput(bus::Bus& bus, const std::string& prefix, const std::string& left, const std::string& right);
  /// The newest complete pair not returned before (nullopt when none arrived).
  std::optional<StereoPair> next();

 private:
  bus::Subscription<msgs::Image> left_, right_;
  std::shared_ptr<const msgs::Image> last_left_, last_right_;
  double t_ = 0.0;
  std::int64_t step_ = 0;
  std::int64_t used_ = -1;
};

/// The viewing ray direction in W (not normalised: z_C = 1) through image point (u, v).
Vec3 viewing_ray_W(const msgs::Image& img, double u, double v);

/// X_WR of the robot carrying the camera, from the image's X_WC and X_RC.
Pose robot_root_pose(const msgs::Image& img);

struct Triangulation {
  bool ok = false;  ///< rays not parallel and the point in front of both cameras
  Vec3 p_W = Vec3::Zero();
  double ray_gap_m = 0.0;
  double depth_left_m = 0.0;  ///< z of the point in the left optical frame
};

Triangulation triangulate(const msgs::Image& left, double u_left, double v_left, const msgs::Image& right,
                          double u_right, double v_right);

}  // namespace periskin::plugins::vision
