// Simulation: a world file brought to life — physics world, bus and plugin instances — and
// the fixed order in which one step runs.
//
// Step k (from t_k = k*dt to t_{k+1}):
//   1. bus clock := (k, t_k); PreStep of every plugin due at k, ascending priority, ties in
//      world-file order;
//   2. physics advances by dt (real-robot mode: only the clock advances; the run is paced
//      to the wall clock and an adapter plugin injects the measured state in PreStep);
//   3. bus clock := (k, t_{k+1}); PostStep of every plugin due at k, same order.
// A message published by plugin A is seen by plugin B at B's next phase after the
// publication in this order: a PostStep subscriber sees PreStep messages of the same step
// and PostStep messages of lower-priority plugins of the same step; it sees messages of
// higher-priority PostStep plugins at its next due step. Nothing depends on threads or time.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/bus/bus.h"
#include "engine/plugin/registry.h"
#include "engine/runner/rate_schedule.h"
#include "engine/world/physics_world.h"
#include "engine/world/world_spec.h"

namespace periskin::runner {

/// Called about 10 times per second of wall time during run(): (sim time, end time).
using ProgressFn = std::function<void(double sim_t, double end_t, double realtime_factor)>;

class Simulation {
 public:
  /// Builds the world, instantiates, configures and resets every plugin. Throws
  /// core::InputError for bad plugin types or parameters (located in the world file).
  Simulation(world::WorldSpec spec, std::filesystem::path output_dir);
  ~Simulation();

  void step();
  /// Steps until sim time reaches `duration`; realtime paces to the wall clock.
  void run(double duration, bool realtime = false, const ProgressFn& progress = {});
  /// Runs every plugin's finish phase (once).
  void finish();

  /// summary.json content: world, seed, steps, sim_time_s, wall_time_s, realtime_factor,
  /// cpu_time_s, cpu_realtime_factor, the scenario statistics (scenario_summary.h),
  /// plugins.<instance>: {type, rate_hz, pre_steps, post_steps, params, ...summary()}.
  nlohmann::json summary() const;
  /// CPU time of the thread that ran the steps of every run() so far (s).
  double cpu_time_s() const { return cpu_time_s_; }

  bus::Bus& bus() { return bus_; }
  world::PhysicsWorld& world() { return *world_; }
  const world::WorldSpec& spec() const { return spec_; }
  const std::filesystem::path& output_dir() const { return output_dir_; }
  plugin::Plugin* plugin(const std::string& instance) const;

 private:
  struct Instance {
    const world::PluginSpec* spec;
    const plugin::PluginInfo* info;
    std::unique_ptr<plugin::Plugin> plugin;
    plugin::Params params;
    RateSchedule schedule;
    int64_t pre_steps = 0;
    int64_t post_steps = 0;
  };

  world::WorldSpec spec_;
  std::filesystem::path output_dir_;
  bus::Bus bus_;
  std::unique_ptr<world::PhysicsWorld> world_;
  std::vector<Instance> instances_;   // world-file order
  std::vector<Instance*> order_;      // execution order (priority, then file order)
  double wall_time_s_ = 0.0;
  double cpu_time_s_ = 0.0;  ///< CPU time of the thread that ran the steps
  bool finished_ = false;
};

}  // namespace periskin::runner
