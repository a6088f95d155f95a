// ModelSearchPath: where package:// and model:// URIs of a URDF are looked up, and the
// resolution of a URDF's mesh references (package://, model://, file://, relative, absolute)
// to files on disk.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace periskin::robot {

/// Folders that hold model packages: package://NAME/rest resolves to the first existing
/// <dir>/NAME/rest (model://NAME/rest likewise), searched in order.
struct ModelSearchPath {
  std::vector<std::filesystem::path> dirs;

  /// A copy with the folders of $PERISKIN_MODEL_PATH and then $ROS_PACKAGE_PATH appended
  /// (colon-separated; empty entries skipped).
  ModelSearchPath with_environment() const;
};

/// Resolves a mesh reference of the URDF `urdf_file`: package://NAME/rest and
/// model://NAME/rest through `search` (also trying the URDF's own package: a folder above
/// the URDF named NAME), file:///abs, absolute paths as they are, relative paths against
/// the URDF's folder. Does not check that the file exists, except that an unresolvable
/// package:// or model:// throws core::InputError naming the URI, the URDF and the folders
/// searched.
std::filesystem::path resolve_model_uri(const std::string& uri,
                                        const std::filesystem::path& urdf_file,
                                        const ModelSearchPath& search);

}  // namespace periskin::robot
