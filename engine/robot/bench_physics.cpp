// The physics benchmark: load, build, then step each robot in its own world per mode.
#include "engine/robot/bench_physics.h"

#include <chrono>
#include <cmath>

#include "engine/robot/multibody_world.h"
#include "engine/robot/sim_robot.h"

namespace periskin::robot {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

nlohmann::json run_mode(const RobotModel& model, ControlMode mode, double sim_seconds,
                        const BenchPhysicsOptions& o) {
  SimRobotOptions so;
  so.control_mode = mode;
  so.time_step = o.step_s;
  for (const auto& j : model.joints) {
    if (!j.is_movable()) continue;
    for (const auto& pattern : o.lock_joint_patterns) {
      if (j.name.find(pattern) != std::string::npos) {
        so.locked_joints.push_back(j.name);
        break;
      }
    }
  }
  MultibodyWorld world;
  const auto t_build = Clock::now();
  SimRobot robot(model, world.world(), so);
  const double build_s = seconds_since(t_build);
  const Kinematics& k = robot.kinematics();
  const Eigen::VectorXd q0 = robot.joint_positions();
  const int steps = std::max(1, static_cast<int>(std::lround(sim_seconds / o.step_s)));
  const auto t0 = Clock::now();
  for (int n = 0; n < steps; ++n) {
    const double t = n * o.step_s;
    const double s = o.amplitude_rad * std::sin(2 * M_PI * o.frequency_hz * t);
    robot.set_position_targets(k.clamp_to_limits((q0.array() + s).matrix()));
    robot.pre_step(o.step_s);
    world.step(o.step_s);
  }
  const double wall_s = seconds_since(t0);
  return {{"build_s", build_s},
          {"steps", steps},
          {"wall_s", wall_s},
          {"steps_per_s", steps / wall_s},
          {"real_time_factor", steps * o.step_s / wall_s},
          {"finite", robot.joint_positions().allFinite()},
          {"locked_joints", so.locked_joints.size()}};
}

}  // namespace

nlohmann::json bench_physics(const std::vector<std::filesystem::path>& urdfs,
                             const ModelSearchPath& search, double sim_seconds,
                             const BenchPhysicsOptions& options) {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& urdf : urdfs) {
    const auto t0 = Clock::now();
    const RobotModel model = load_robot_model(urdf, search);
    const double load_s = seconds_since(t0);
    const Kinematics k(model);
    robots.push_back({{"urdf", urdf.string()},
                      {"name", model.name},
                      {"bodies", model.links.size()},
                      {"dofs", k.num_dofs()},
                      {"load_s", load_s},
                      {"motor", run_mode(model, ControlMode::kMotor, sim_seconds, options)},
                      {"pd_torque", run_mode(model, ControlMode::kPdTorque, sim_seconds, options)}});
  }
  return {{"benchmark", "physics"},
          {"step_s", options.step_s},
          {"sim_seconds", sim_seconds},
          {"robots", robots}};
}

}  // namespace periskin::robot
