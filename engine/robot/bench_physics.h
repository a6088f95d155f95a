// bench_physics: how fast robots simulate in Bullet at a 1 ms step, with joint motors and
// with PD torques (the body of `periskin bench physics`).
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "engine/robot/model_search_path.h"

namespace periskin::robot {

struct BenchPhysicsOptions {
  double step_s = 0.001;
  /// Joints whose name contains one of these are locked (the legs of the official iCub).
  std::vector<std::string> lock_joint_patterns{"hip_", "knee", "ankle_"};
  /// Every other joint follows q0 + amplitude * sin(2 pi f t) (clamped to its limits).
  double amplitude_rad = 0.1;
  double frequency_hz = 0.5;
};

/// For each URDF: load and build times, then `sim_seconds` of simulated time per control
/// mode, reported as steps per second and as the ratio of simulated to wall-clock time
/// ("real_time_factor", > 1 is faster than real time). Throws core::InputError for a bad URDF.
nlohmann::json bench_physics(const std::vector<std::filesystem::path>& urdfs,
                             const ModelSearchPath& search, double sim_seconds,
                             const BenchPhysicsOptions& options = {});

}  // namespace periskin::robot
