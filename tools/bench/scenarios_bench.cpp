// periskin bench scenarios: how many times faster than real time the paper's scenario worlds
// run on one core (simulated time over the stepping thread's CPU time), each against the
// same world with its plugins removed — the robot's physics alone — in the same run.
#include <filesystem>

#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "engine/world/world_override.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

/// CPU seconds of the steps of `sim_s` simulated seconds (configure excluded).
double cpu_seconds(world::WorldSpec spec, double sim_s) {
  const auto out = std::filesystem::temp_directory_path() / ("periskin_bench_scenarios_" + spec.name);
  runner::Simulation sim(std::move(spec), out);
  sim.run(sim_s);
  return sim.cpu_time_s();
}

nlohmann::json bench_scenarios(const BenchOptions& opt) {
  const std::filesystem::path worlds = std::filesystem::path(PERISKIN_SOURCE_DIR) / "worlds";
  const std::filesystem::path model =
      std::filesystem::path(PERISKIN_SOURCE_DIR) / "out/external_objects_learning/pps_model.json";
  const double sim_s = std::max(2.0, 20.0 * opt.scale);
  nlohmann::json j;
  j["simulated_s_per_run"] = sim_s;
  for (const std::string name : {"external_objects_learning", "double_touch_learning", "avoidance", "reaching"}) {
    world::WorldSpec spec = world::load_world_file(worlds / (name + ".yaml"));
    if (name == "avoidance" || name == "reaching") {
      if (!std::filesystem::exists(model)) {
        j[name] = {{"skipped", "needs " + model.string() + " (run worlds/external_objects_learning.yaml)"}};
        continue;
      }
      world::apply_param_override(spec, "pps.model=" + model.string());
    }
    world::WorldSpec bare = spec;
    bare.plugins.clear();
    // Interleaved, median of three.
    std::vector<double> with, without;
    for (int r = 0; r < 3; ++r) {
      with.push_back(cpu_seconds(spec, sim_s));
      without.push_back(cpu_seconds(bare, sim_s));
    }
    std::sort(with.begin(), with.end());
    std::sort(without.begin(), without.end());
    const double w = with[1], b = without[1];
    j[name] = {{"cpu_realtime_factor", sim_s / w},
               {"baseline_physics_only_cpu_realtime_factor", sim_s / b},
               {"cost_ratio_vs_physics_only", w / b}};
  }
  return j;
}

}  // namespace

PERISKIN_BENCH("scenarios", "the paper's scenario worlds: x real time on one core, against their robot physics alone",
               bench_scenarios);

}  // namespace periskin::bench
