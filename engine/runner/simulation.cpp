#include "engine/runner/simulation.h"
#include "engine/runner/scenario_summary.h"

#include <algorithm>
#include <thread>

#include <time.h>

#include "engine/core/error.h"
#include "engine/world/yaml_reader.h"

namespace periskin::runner {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Simulation::Simulation(world::WorldSpec spec, fs::path output_dir)
    : spec_(std::move(spec)), output_dir_(std::move(output_dir)) {
  std::error_code ec;
  fs::create_directories(output_dir_, ec);
  if (ec) throw core::InputError(output_dir_.string() + ": cannot create output folder: " + ec.message());
  world_ = std::make_unique<world::PhysicsWorld>(spec_.physics);
  for (const auto& o : spec_.objects) world_->add_object(o);
  for (size_t i = 0; i < spec_.robots.size(); ++i) {
    try {
      world_->add_robot(spec_.robots[i], spec_.model_paths);
    } catch (const core::InputError& e) {
      throw core::InputError(spec_.file.string() + ": robots[" + std::to_string(i) + "] (" +
                             spec_.robots[i].name + "): " + e.what());
    }
  }

  // Instantiate and validate every plugin before configuring any.
  auto& registry = plugin::Registry::instance();
  instances_.reserve(spec_.plugins.size());
  for (size_t i = 0; i < spec_.plugins.size(); ++i) {
    const auto& ps = spec_.plugins[i];
    const std::string where = core::location_prefix(spec_.file.string(), ps.line, ps.column) +
                              "plugins[" + std::to_string(i) + "] (" + ps.name + "): ";
    const plugin::PluginInfo* info = nullptr;
    try {
      info = &registry.find(ps.type);
    } catch (const core::InputError& e) {
      throw core::InputError(where + e.what());
    }
    world::Located params_at{ps.params, spec_.file.string(),
                             "plugins[" + std::to_string(i) + "].params"};
    if (!ps.params.IsDefined() || ps.params.IsNull()) {
      // Point at the block itself when there is no params map.
      params_at.node = YAML::Node(YAML::NodeType::Null);
    }
    plugin::Params params;
    try {
      params = plugin::Params::validate(info->schema(), params_at);
    } catch (const core::InputError& e) {
      std::string msg = e.what();
      if (msg.rfind(spec_.file.string() + ": ", 0) == 0) {
        // No position known inside the params: use the block's.
        msg = where + msg.substr(spec_.file.string().size() + 2);
      }
      throw core::InputError(msg);
    }
    Instance inst{&ps, info, std::unique_ptr<plugin::Plugin>(info->create()), std::move(params),
                  RateSchedule(ps.rate_hz, spec_.physics.time_step)};
    instances_.push_back(std::move(inst));
  }
  for (auto& inst : instances_) order_.push_back(&inst);
  std::stable_sort(order_.begin(), order_.end(), [](const Instance* a, const Instance* b) {
    return a->spec->priority < b->spec->priority;
  });

  // Errors a plugin raises about its input get the position of its block, unless they are
  // already located in the world file (a parameter).
  auto located = [this](const Instance& inst, const core::InputError& e) {
    const std::string msg = e.what();
    if (msg.rfind(spec_.file.string() + ":", 0) == 0) return core::InputError(msg);
    const size_t index = static_cast<size_t>(&inst - instances_.data());
    return core::InputError(core::location_prefix(spec_.file.string(), inst.spec->line,
                                                  inst.spec->column) +
                            "plugins[" + std::to_string(index) + "] (" + inst.spec->name +
                            "): " + msg);
  };
  bus_.set_clock(0, 0.0);
  for (auto& inst : instances_) {
    plugin::ConfigureContext ctx(inst.spec->name, bus_, inst.params, *world_, spec_, output_dir_,
                                 inst.schedule.rate_hz());
    try {
      inst.plugin->configure(ctx);
    } catch (const core::InputError& e) {
      throw located(inst, e);
    }
  }
  for (auto* inst : order_) {
    plugin::ResetContext ctx(inst->spec->name, bus_, *world_);
    try {
      inst->plugin->reset(ctx);
    } catch (const core::InputError& e) {
      throw located(*inst, e);
    }
  }
}

Simulation::~Simulation() {
  // Plugins may hold references into the world: destroy them first.
  instances_.clear();
}

plugin::Plugin* Simulation::plugin(const std::string& instance) const {
  for (const auto& inst : instances_) {
    if (inst.spec->name == instance) return inst.plugin.get();
  }
  return nullptr;
}

void Simulation::step() {
  const int64_t k = world_->step_count();
  bus_.set_clock(k, world_->time());
  for (auto* inst : order_) {
    if (!inst->schedule.due(k)) continue;
    plugin::PreStepContext ctx(inst->spec->name, bus_, *world_);
    inst->plugin->pre_step(ctx);
    ++inst->pre_steps;
  }
  if (spec_.mode == world::RunMode::kRealRobot) {
    world_->advance_clock();
  } else {
    world_->step();
  }
  bus_.set_clock(k, world_->time());
  const world::PhysicsWorld& snapshot = *world_;
  for (auto* inst : order_) {
    if (!inst->schedule.due(k)) continue;
    plugin::PostStepContext ctx(inst->spec->name, bus_, snapshot);
    inst->plugin->post_step(ctx);
    ++inst->post_steps;
  }
}

namespace {
double thread_cpu_time_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
}  // namespace

void Simulation::run(double duration, bool realtime, const ProgressFn& progress) {
  // A real robot lives in wall-clock time.
  realtime = realtime || spec_.mode == world::RunMode::kRealRobot;
  const int64_t end_step = static_cast<int64_t>(std::llround(duration / spec_.physics.time_step));
  const auto start = Clock::now();
  const double start_cpu = thread_cpu_time_s();
  const double start_sim = world_->time();
  auto last_report = start;
  while (world_->step_count() < end_step) {
    step();
    const auto now = Clock::now();
    if (realtime) {
      const double ahead = (world_->time() - start_sim) -
                           std::chrono::duration<double>(now - start).count();
      if (ahead > 0.002) std::this_thread::sleep_for(std::chrono::duration<double>(ahead));
    }
    if (progress && now - last_report > std::chrono::milliseconds(100)) {
      last_report = now;
      const double wall = std::chrono::duration<double>(now - start).count();
      progress(world_->time(), end_step * spec_.physics.time_step,
               wall > 0 ? (world_->time() - start_sim) / wall : 0.0);
    }
  }
  wall_time_s_ += std::chrono::duration<double>(Clock::now() - start).count();
  cpu_time_s_ += thread_cpu_time_s() - start_cpu;
  if (progress) {
    progress(world_->time(), end_step * spec_.physics.time_step,
             wall_time_s_ > 0 ? (world_->time() - start_sim) / wall_time_s_ : 0.0);
  }
}

void Simulation::finish() {
  if (finished_) return;
  finished_ = true;
  bus_.set_clock(world_->step_count(), world_->time());
  for (auto* inst : order_) {
    plugin::FinishContext ctx(inst->spec->name, bus_, *world_, output_dir_);
    inst->plugin->finish(ctx);
  }
}

nlohmann::json Simulation::summary() const {
  nlohmann::json j;
  j["world"] = spec_.name;
  j["world_file"] = spec_.file.string();
  j["mode"] = spec_.mode == world::RunMode::kRealRobot ? "real_robot" : "simulation";
  j["seed"] = spec_.seed;
  j["steps"] = world_->step_count();
  j["time_step_s"] = spec_.physics.time_step;
  j["sim_time_s"] = world_->time();
  j["wall_time_s"] = wall_time_s_;
  j["realtime_factor"] = wall_time_s_ > 0 ? world_->time() / wall_time_s_ : 0.0;
  // The simulation loop is one thread: its CPU time is the speed on one dedicated core,
  // whatever else the machine runs.
  j["cpu_time_s"] = cpu_time_s_;
  j["cpu_realtime_factor"] = cpu_time_s_ > 0 ? world_->time() / cpu_time_s_ : 0.0;
  j["bus_messages"] = bus_.published();
  nlohmann::json plugins = nlohmann::json::object();
  for (const auto& inst : instances_) {
    nlohmann::json p = inst.plugin->summary();
    if (!p.is_object()) p = nlohmann::json{{"value", p}};
    p["type"] = inst.spec->type;
    p["rate_hz"] = inst.schedule.rate_hz();
    p["priority"] = inst.spec->priority;
    p["pre_steps"] = inst.pre_steps;
    p["post_steps"] = inst.post_steps;
    p["params"] = inst.params.to_json();
    plugins[inst.spec->name] = p;
  }
  j["plugins"] = plugins;
  const nlohmann::json scenario = scenario_summary(plugins, world_->time());
  for (const auto& [key, value] : scenario.items()) j[key] = value;
  return j;
}

}  // namespace periskin::runner
