// Loading world files (YAML) into a validated WorldSpec. The format is documented in
// docs/world-files.md; every error names the file, line, column, field and expectation.
#pragma once

#include <filesystem>

#include "engine/world/world_spec.h"
#include "engine/world/yaml_reader.h"

namespace periskin::world {

/// Hard limits that keep a bad file from exhausting the machine.
inline constexpr size_t kMaxObjects = 100000;
inline constexpr size_t kMaxPlugins = 1000;
inline constexpr double kMaxDuration = 1.0e6;   // s
inline constexpr double kMaxSteps = 1.0e10;     // duration / time_step

WorldSpec load_world_file(const std::filesystem::path& file);

/// Parses an object block (also used by plugins that spawn objects from their parameters).
ObjectSpec parse_object(const Located& block);
/// Parses `position` / `rpy` / `rpy_deg` keys of a map into a pose.
Pose parse_pose(const MapReader& map);

}  // namespace periskin::world
