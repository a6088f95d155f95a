// Camera descriptions of a robot (robots/<robot>/cameras.yaml, format version 1): for each
// named camera the frame it is fixed to, its pose X_FC in that frame, its intrinsics, clip
// range and default rate. The file documents the format; robots/icub/cameras.yaml is the
// reference.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "engine/core/frames.h"
#include "engine/render/camera_intrinsics.h"

namespace periskin::render {

struct CameraDescription {
  std::string name;   ///< key under `cameras:` (e.g. left)
  std::string frame;  ///< robot frame F the camera is fixed to (e.g. l_eye)
  Pose X_FC = Pose::Identity();  ///< optical frame C in F
  CameraIntrinsics intrinsics;
  double rate_hz = 30.0;
};

/// Cameras by name. Throws core::InputError "file:line:col: cameras.left.fx: expected ..."
/// for a missing or unreadable file, an unknown version or key, a missing field, a
/// non-finite or out-of-range number (sizes 1..16384 px, positive focal lengths,
/// 0 < near_clip < far_clip).
std::map<std::string, CameraDescription> load_camera_descriptions(
    const std::filesystem::path& file);

/// The cameras.yaml beside a robot's URDF (same folder), if there is one; empty otherwise.
std::filesystem::path camera_file_beside(const std::filesystem::path& urdf_file);

}  // namespace periskin::render
