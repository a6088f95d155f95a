// periskin bench physics: steps per second of robots at a 1 ms step, with joint motors and
// with PD torques, as ratios to real time (engine/robot/bench_physics.h). Robots: the
// project's robots/icub, and the official iCub model when package://iCub resolves through
// $PERISKIN_MODEL_PATH (e.g. PERISKIN_MODEL_PATH=/path/to/icub-models).
#include <filesystem>

#include "engine/robot/bench_physics.h"
#include "engine/robot/model_search_path.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

nlohmann::json physics_bench(const BenchOptions& opt) {
  namespace fs = std::filesystem;
  const robot::ModelSearchPath search = robot::ModelSearchPath{}.with_environment();
  std::vector<fs::path> urdfs;
  const fs::path own = fs::path(PERISKIN_SOURCE_DIR) / "robots/icub/icub.urdf";
  if (fs::exists(own)) urdfs.push_back(own);
  for (const auto& dir : search.dirs) {
    const fs::path official = dir / "iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf";
    if (fs::exists(official)) {
      urdfs.push_back(official);
      break;
    }
  }
  nlohmann::json j = robot::bench_physics(urdfs, search, std::max(0.05, 2.0 * opt.scale));
  if (urdfs.size() < 2) {
    j["note"] = "official iCub model not found: set PERISKIN_MODEL_PATH to a folder holding iCub/";
  }
  return j;
}

PERISKIN_BENCH("physics", "robot steps per second with motors and PD torques (x real time)",
               physics_bench);

}  // namespace
}  // namespace periskin::bench
