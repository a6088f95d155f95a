// periskin run WORLD.yaml [--seed N] [--duration SEC] [--out DIR] [--set INST.PARAM=VALUE]...
//                         [--realtime] [--real-robot] [--no-progress]
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "engine/world/world_override.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

struct RunOptions {
  std::string world;
  std::optional<uint64_t> seed;
  std::optional<double> duration;
  std::string out;
  std::vector<std::string> overrides;
  bool realtime = false;
  bool no_progress = false;
  bool real_robot = false;
};

void print_progress(double t, double end, double rtf) {
  const int width = 30;
  const double f = end > 0 ? std::min(1.0, t / end) : 1.0;
  const int filled = static_cast<int>(f * width);
  std::fprintf(stderr, "\r[%.*s%*s] %3d%%  %.2f / %.2f s  %.1fx real time", filled,
               "##############################", width - filled, "", static_cast<int>(f * 100), t,
               end, rtf);
  std::fflush(stderr);
}

int run(const RunOptions& o) {
  world::WorldSpec spec = world::load_world_file(o.world);
  for (const auto& a : o.overrides) world::apply_param_override(spec, a);
  if (o.seed) spec.seed = *o.seed;
  if (o.duration) spec.duration = *o.duration;
  if (o.real_robot) spec.mode = world::RunMode::kRealRobot;
  std::filesystem::path out = !o.out.empty()           ? std::filesystem::path(o.out)
                              : !spec.outputs.dir.empty() ? spec.outputs.dir
                                                          : std::filesystem::path("out") / spec.name;

  runner::Simulation sim(std::move(spec), out);
  const bool progress = !o.no_progress && ::isatty(2);
  sim.run(sim.spec().duration, o.realtime, progress ? runner::ProgressFn(print_progress) : nullptr);
  if (progress) std::fprintf(stderr, "\n");
  sim.finish();
  const nlohmann::json summary = sim.summary();
  core::write_file_atomic(out / "summary.json", summary.dump(2) + "\n");
  std::cout << "periskin: " << sim.spec().name << ": " << summary["steps"] << " steps, "
            << summary["sim_time_s"].get<double>() << " s simulated in "
            << summary["wall_time_s"].get<double>() << " s ("
            << summary["realtime_factor"].get<double>() << "x real time; "
            << summary["cpu_realtime_factor"].get<double>() << "x on one core's CPU time)\n"
            << "results: " << std::filesystem::absolute(out).lexically_normal().string() << "\n";
  return 0;
}

CommandAction setup(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  app.add_option("world", o->world, "world file (YAML, see docs/world-files.md)")->required();
  app.add_option("--seed", o->seed, "override the world's seed");
  app.add_option("--duration", o->duration, "override the world's duration (simulated s)")
      ->check(CLI::Range(0.0, 1.0e6));
  app.add_option("--out", o->out,
                 "output folder (default: the world's outputs.dir, else out/<world name>)");
  app.add_option("--set", o->overrides,
                 "override a plugin parameter: INSTANCE.PARAM=VALUE (YAML value; repeatable), "
                 "e.g. --set ctl.behaviour=off");
  app.add_flag("--realtime", o->realtime, "pace the simulation to the wall clock");
  app.add_flag("--real-robot", o->real_robot,
               "real-robot mode: no physics, paced to the wall clock; an adapter plugin (yarp) "
               "brings the robot's measured state");
  app.add_flag("--no-progress", o->no_progress, "no progress bar (it is shown only on a terminal)");
  app.footer(
      "Writes summary.json (world, seed, steps, sim_time_s, wall_time_s, realtime_factor, "
      "cpu_time_s, cpu_realtime_factor, "
      "plugins) and every plugin's outputs into the output folder.\n"
      "Exit codes: 0 success, 2 bad input (world file, arguments), 1 other failure.");
  return [o] { return run(*o); };
}

PERISKIN_CLI_COMMAND("run", "run a world file headless, as fast as possible", setup);

}  // namespace
}  // namespace periskin::cli
