// Resolution of URDF mesh references through a ModelSearchPath.
#include "engine/robot/model_search_path.h"

#include <cstdlib>
#include <sstream>

#include "engine/core/error.h"

namespace periskin::robot {
namespace fs = std::filesystem;

namespace {

void append_path_list(const char* env_name, std::vector<fs::path>& dirs) {
  const char* value = std::getenv(env_name);
  if (!value) return;
  std::stringstream list(value);
  std::string entry;
  while (std::getline(list, entry, ':')) {
    if (!entry.empty()) dirs.emplace_back(entry);
  }
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

}  // namespace

ModelSearchPath ModelSearchPath::with_environment() const {
  ModelSearchPath result = *this;
  append_path_list("PERISKIN_MODEL_PATH", result.dirs);
  append_path_list("ROS_PACKAGE_PATH", result.dirs);
  return result;
}

fs::path resolve_model_uri(const std::string& uri, const fs::path& urdf_file,
                           const ModelSearchPath& search) {
  const fs::path urdf_dir = urdf_file.parent_path();
  for (const std::string scheme : {"package://", "model://"}) {
    if (!starts_with(uri, scheme)) continue;
    const std::string rest = uri.substr(scheme.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
    if (package.empty()) {
      throw core::InputError(urdf_file.string() + ": mesh URI '" + uri +
                             "' names no package (expected " + scheme + "NAME/path)");
    }
    // Search path first, then the URDF's own package (a folder above it named NAME).
    for (const auto& dir : search.dirs) {
      const fs::path candidate = dir / package / inside;
      if (fs::exists(candidate)) return candidate;
    }
    for (fs::path dir = fs::absolute(urdf_dir); !dir.empty(); dir = dir.parent_path()) {
      if (dir.filename() == package && fs::exists(dir / inside)) return dir / inside;
      if (dir == dir.parent_path()) break;
    }
    std::string searched;
    for (const auto& dir : search.dirs) searched += (searched.empty() ? "" : ", ") + dir.string();
    throw core::InputError(urdf_file.string() + ": cannot resolve mesh URI '" + uri +
                           "': no folder '" + package + "/" + inside + "' in the model search path [" +
                           searched +
                           "] (add the folder that contains '" + package +
                           "' with --model-path, model_paths, PERISKIN_MODEL_PATH or "
                           "ROS_PACKAGE_PATH)");
  }
  if (starts_with(uri, "file://")) return fs::path(uri.substr(7));
  const fs::path path(uri);
  if (path.is_absolute()) return path;
  return urdf_dir / path;
}

}  // namespace periskin::robot
