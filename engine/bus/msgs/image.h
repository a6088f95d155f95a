// Topics camera/<camera>/image and camera/<camera>/depth (publisher: plugin camera): one
// rendered eye-camera image with the camera's intrinsics and pose at the time it was taken.
//
// Pixels: rows top to bottom, `step` bytes per row, pixel (i, j) = column i, row j, centre
// at (i + 0.5, j + 0.5) in the continuous image coordinates of the pinhole model
// u = fx x / z + cx, v = fy y / z + cy for p_CP = (x, y, z) in the optical frame C (+z
// forward, +x right, +y down). Encodings: "rgb8" (3 bytes per pixel, R G B) and "32FC1"
// (depth: one little-endian float32 per pixel, z of the visible surface in m, 0 = nothing
// within [near_clip, far_clip]).
// Frames: X_WC = (p_WC, q_WC [w, x, y, z]) is the optical frame in the world W; X_RC the
// same in the robot root frame R; `frame` names the robot frame the camera is fixed to.
// JSON (recordings): every field; data as base64 text in `data_base64` (a 320x240 rgb8
// image is 100 KiB of text), so recordings replay exactly.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/bus/msgs/json_eigen.h"

namespace periskin::msgs {

struct PinholeIntrinsics {
  int width = 0, height = 0;  ///< pixels
  double fx = 0, fy = 0, cx = 0, cy = 0;  ///< pixels
  double near_clip = 0, far_clip = 0;     ///< m
  std::array<double, 5> distortion{0, 0, 0, 0, 0};  ///< k1 k2 p1 p2 k3 (not applied)
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(PinholeIntrinsics, width, height, fx, fy, cx, cy, near_clip,
                                   far_clip, distortion)

struct Image {
  static constexpr const char* kType = "periskin.msgs.Image";
  std::string camera;    ///< camera name, e.g. "left"
  std::string robot;     ///< robot carrying the camera
  std::string frame;     ///< robot frame the camera is fixed to, e.g. "l_eye"
  std::int64_t frame_index = 0;  ///< images this camera took before this one
  int width = 0, height = 0;
  std::string encoding;  ///< "rgb8" or "32FC1"
  int step = 0;          ///< bytes per row
  std::vector<std::uint8_t> data;
  PinholeIntrinsics intrinsics;
  Eigen::Vector3d p_WC = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WC = Eigen::Quaterniond::Identity();
  Eigen::Vector3d p_RC = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_RC = Eigen::Quaterniond::Identity();

  /// Depth images: the float at pixel (i, j).
  float depth_at(int i, int j) const;
  /// Colour images: the three bytes of pixel (i, j).
  const std::uint8_t* rgb_at(int i, int j) const {
    return &data[static_cast<std::size_t>(j) * step + static_cast<std::size_t>(i) * 3];
  }
};

void to_json(nlohmann::json& j, const Image& m);
void from_json(const nlohmann::json& j, Image& m);

}  // namespace periskin::msgs
