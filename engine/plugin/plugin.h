// The plugin interface.
//
// A plugin implements only the phases it needs:
//   configure(ConfigureContext&)  once, in world-file order, before the first step: read
//                                 parameters, advertise and subscribe topics, add objects.
//   reset(ResetContext&)          once after every plugin is configured (and on a reset):
//                                 bring learnable state and caches to their initial values.
//   pre_step(PreStepContext&)     before physics, read-write world (move kinematic objects,
//                                 command joints), at the plugin's rate, by priority.
//   post_step(PostStepContext&)   after physics, read-only world snapshot (sense, learn,
//                                 decide), at the plugin's rate, by priority.
//   finish(FinishContext&)        once after the last step: write files into the output dir.
// and may report figures for summary.json through summary().
//
// Register a plugin with PERISKIN_PLUGIN (registry.h). The class needs a default
// constructor and `static plugin::Schema schema();`.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/bus/bus.h"
#include "engine/core/rng.h"
#include "engine/plugin/params.h"
#include "engine/world/physics_world.h"
#include "engine/world/world_spec.h"

namespace periskin::plugin {

/// What every phase knows: who the plugin is, the clock and the bus.
class ContextBase {
 public:
  ContextBase(const std::string& instance, bus::Bus& bus, int64_t step, double t)
      : instance_(instance), bus_(bus), step_(step), t_(t) {}
  const std::string& instance_name() const { return instance_; }
  bus::Bus& bus() const { return bus_; }
  int64_t step() const { return step_; }  ///< physics step index k
  double t() const { return t_; }         ///< sim time of this phase, s

 private:
  const std::string& instance_;
  bus::Bus& bus_;
  int64_t step_;
  double t_;
};

class ConfigureContext : public ContextBase {
 public:
  ConfigureContext(const std::string& instance, bus::Bus& bus, const Params& params,
                   world::PhysicsWorld& world, const world::WorldSpec& spec,
                   std::filesystem::path output_dir, double rate_hz)
      : ContextBase(instance, bus, 0, 0.0), params_(params), world_(world), spec_(spec),
        output_dir_(std::move(output_dir)), rate_hz_(rate_hz) {}
  const Params& params() const { return params_; }
  world::PhysicsWorld& world() const { return world_; }
  const world::WorldSpec& world_spec() const { return spec_; }
  const std::filesystem::path& output_dir() const { return output_dir_; }
  /// The rate the plugin runs at (Hz); the physics rate when the world file gives none.
  double rate_hz() const { return rate_hz_; }
  /// The robot a string parameter names (e.g. `robot`); a located error when the world has
  /// no robot of that name.
  robot::SimRobot& robot_param(const std::string& param) const {
    const std::string name = params_.get_string(param);
    if (!world_.has_robot(name)) params_.fail(param, "the name of a robot in the world");
    return world_.robot(name);
  }
  /// The string parameter `param` naming another plugin instance of `type` in this world
  /// ("" when not given); a located error when the world has no such instance.
  std::string instance_param(const std::string& param, const std::string& type) const {
    const std::string name = params_.get_string(param);
    if (name.empty()) return name;
    for (const auto& p : spec_.plugins) {
      if (p.name == name && p.type == type) return name;
    }
    params_.fail(param, "the instance name of a " + type + " plugin of this world ('" + name + "' is none)");
  }
  /// A random stream unique to this plugin instance (and sub-stream name), from the seed.
  core::RngStream rng(const std::string& stream = "") const {
    return core::RngStream(spec_.seed, "plugin/" + instance_name() + "/" + stream);
  }

 private:
  const Params& params_;
  world::PhysicsWorld& world_;
  const world::WorldSpec& spec_;
  std::filesystem::path output_dir_;
  double rate_hz_;
};

class ResetContext : public ContextBase {
 public:
  ResetContext(const std::string& instance, bus::Bus& bus, world::PhysicsWorld& world)
      : ContextBase(instance, bus, world.step_count(), world.time()), world_(world) {}
  world::PhysicsWorld& world() const { return world_; }

 private:
  world::PhysicsWorld& world_;
};

class PreStepContext : public ContextBase {
 public:
  PreStepContext(const std::string& instance, bus::Bus& bus, world::PhysicsWorld& world)
      : ContextBase(instance, bus, world.step_count(), world.time()), world_(world) {}
  world::PhysicsWorld& world() const { return world_; }

 private:
  world::PhysicsWorld& world_;
};

class PostStepContext : public ContextBase {
 public:
  /// Step k's PostStep runs at t = (k + 1) * time_step, after physics advanced.
  PostStepContext(const std::string& instance, bus::Bus& bus, const world::PhysicsWorld& world)
      : ContextBase(instance, bus, world.step_count() - 1, world.time()), world_(world) {}
  const world::PhysicsWorld& world() const { return world_; }

 private:
  const world::PhysicsWorld& world_;
};

class FinishContext : public ContextBase {
 public:
  FinishContext(const std::string& instance, bus::Bus& bus, const world::PhysicsWorld& world,
                std::filesystem::path output_dir)
      : ContextBase(instance, bus, world.step_count(), world.time()), world_(world),
        output_dir_(std::move(output_dir)) {}
  const world::PhysicsWorld& world() const { return world_; }
  const std::filesystem::path& output_dir() const { return output_dir_; }

 private:
  const world::PhysicsWorld& world_;
  std::filesystem::path output_dir_;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  virtual void configure(ConfigureContext& ctx) = 0;
  virtual void reset(ResetContext&) {}
  virtual void pre_step(PreStepContext&) {}
  virtual void post_step(PostStepContext&) {}
  virtual void finish(FinishContext&) {}
  /// Figures for summary.json under plugins.<instance name>.
  virtual nlohmann::json summary() const { return nlohmann::json::object(); }
};

}  // namespace periskin::plugin
