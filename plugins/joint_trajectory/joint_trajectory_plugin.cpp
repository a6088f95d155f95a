// joint_trajectory: drives chosen joints of a robot through a scripted trajectory —
// piecewise-linear joint positions between waypoints — and reports how well they follow.
//
// Phase: PreStep (position targets), PostStep (tracking error), at the plugin's rate
// (default every step). Joints not named keep the targets they have (their initial pose).
// Parameters:
//   robot   string       robot name in the world                         (required)
//   times   double list  waypoint times, s, strictly increasing, first >= 0  (required)
//   joints  map          joint name -> list of positions (rad or m), one per time (required)
//   loop    bool         restart after the last waypoint                    (false)
// Output in summary.json: per joint the largest |q - q*| over the run after `settle_s`
//   (rad), and the final error.
//   settle_s double s    errors are counted from this time on              (0.5)
#include <cmath>

#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"

namespace periskin::plugins {

class JointTrajectoryPlugin : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    plugin::Schema s;
    s.add("robot", plugin::ParamType::kString, "robot name in the world");
    s.add("times", plugin::ParamType::kDoubleList, "waypoint times").unit("s").range(0, 1e6);
    s.add("joints", plugin::ParamType::kMap, "joint name -> positions, one per waypoint (rad or m)");
    s.add("loop", plugin::ParamType::kBool, "restart after the last waypoint").def(false);
    s.add("settle_s", plugin::ParamType::kDouble, "errors are counted from this time on")
        .unit("s").range(0, 1e6).def(0.5);
    return s;
  }

  void configure(plugin::ConfigureContext& ctx) override {
    const auto& p = ctx.params();
    robot_ = ctx.robot_param("robot").name();
    times_ = p.get_doubles("times");
    if (times_.empty()) p.fail("times", "at least one waypoint time");
    for (size_t i = 1; i < times_.size(); ++i) {
      if (times_[i] <= times_[i - 1]) p.fail("times", "strictly increasing times");
    }
    loop_ = p.get_bool("loop");
    settle_s_ = p.get_double("settle_s");
    const robot::SimRobot& r = ctx.world().robot(robot_);
    const world::Located joints = p.get_node("joints");
    for (const auto& kv : joints.node) {
      const std::string name = kv.first.Scalar();
      const world::Located values = joints.child(kv.second, name);
      Track t;
      t.name = name;
      try {
        t.dof = r.kinematics().dof_index(name);
      } catch (const core::InputError&) {
        values.fail("a joint of robot '" + robot_ + "' (" + name + " is none)");
      }
      if (r.is_locked(t.dof)) values.fail("a joint that is not locked");
      t.q = values.as_doubles(times_.size(), times_.size());
      const double lo = r.kinematics().dof_lower()[t.dof], hi = r.kinematics().dof_upper()[t.dof];
      for (size_t i = 0; i < t.q.size(); ++i) {
        if (t.q[i] < lo - 1e-9 || t.q[i] > hi + 1e-9) {
          values.element(values.node[i], i)
              .fail("a position within the joint limits [" + std::to_string(lo) + ", " +
                    std::to_string(hi) + "]");
        }
      }
      tracks_.push_back(std::move(t));
    }
    if (tracks_.empty()) p.fail("joints", "at least one joint");
  }

  void pre_step(plugin::PreStepContext& ctx) override {
    robot::SimRobot& r = ctx.world().robot(robot_);
    for (auto& t : tracks_) {
      t.target = target(t, ctx.t());
      r.set_position_target(t.dof, t.target);
    }
  }

  void post_step(plugin::PostStepContext& ctx) override {
    const Eigen::VectorXd q = ctx.world().robot(robot_).joint_positions();
    for (auto& t : tracks_) {
      t.last_error = std::abs(q[t.dof] - target(t, ctx.t()));
      if (ctx.t() >= settle_s_) t.max_error = std::max(t.max_error, t.last_error);
    }
  }

  nlohmann::json summary() const override {
    nlohmann::json j = nlohmann::json::object();
    double worst = 0.0;
    for (const auto& t : tracks_) {
      j["joints"][t.name] = {{"max_error_rad", t.max_error}, {"final_error_rad", t.last_error}};
      worst = std::max(worst, t.max_error);
    }
    j["max_error_rad"] = worst;
    return j;
  }

 private:
  struct Track {
    std::string name;
    int dof = -1;
    std::vector<double> q;
    double target = 0.0;
    double max_error = 0.0;
    double last_error = 0.0;
  };

  double target(const Track& t, double time) const {
    const double period = times_.back();
    if (loop_ && period > 0.0 && time > period) time = std::fmod(time, period);
    if (time <= times_.front()) return t.q.front();
    for (size_t i = 1; i < times_.size(); ++i) {
      if (time <= times_[i]) {
        const double f = (time - times_[i - 1]) / (times_[i] - times_[i - 1]);
        return t.q[i - 1] + f * (t.q[i] - t.q[i - 1]);
      }
    }
    return t.q.back();
  }

  std::string robot_;
  std::vector<double> times_;
  bool loop_ = false;
  double settle_s_ = 0.5;
  std::vector<Track> tracks_;
};

PERISKIN_PLUGIN(JointTrajectoryPlugin, "joint_trajectory",
                "drives joints through piecewise-linear waypoints and reports tracking errors")

}  // namespace periskin::plugins
