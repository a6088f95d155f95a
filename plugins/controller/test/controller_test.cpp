// The avoidance/reaching controller on robots/icub, driven by a synthetic activation source
// (a test plugin publishing TaxelActivations for taxels on the left forearm):
// avoidance moves the activated point along -N at ~0.1 m/s and the arm returns home after the
// idle time; reaching moves along +N; static and receding objects (activations 0) trigger no
// movement; behaviour switches at run time over the bus; bad parameters are named.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/bus/msgs/controller_behaviour.h"
#include "engine/bus/msgs/controller_state.h"
#include "engine/bus/msgs/taxel_activations.h"
#include "engine/core/error.h"
#include "engine/plugin/registry.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "plugins/controller/activation_target.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

// Publishes activations of taxels on a part, PostStep. mode "window": every taxel at
// `activation` while t_on <= t < t_off, else 0. mode "object": a virtual point stimulus
// moving from object_start at object_velocity (W); a taxel is active, 1 - |s| / 0.2, while the
// stimulus is within 0.2 m above it and approaching it (TTC in (0, 3] s), else 0.
class SyntheticActivations : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("part", ParamType::kString, "part name");
    s.add("robot", ParamType::kString, "robot").def(std::string("icub"));
    s.add("frame", ParamType::kString, "attachment frame");
    s.add("taxels", ParamType::kDoubleList, "taxel positions in F, 3 per taxel").range(-1, 1);
    s.add("normal", ParamType::kVec3, "taxel normal in F (all taxels)").range(-1, 1);
    s.add("mode", ParamType::kString, "window or object").choices({"window", "object"});
    s.add("activation", ParamType::kDouble, "window activation").range(0, 1).def(0.8);
    s.add("t_on", ParamType::kDouble, "window start").def(0.2);
    s.add("t_off", ParamType::kDouble, "window end").def(0.7);
    s.add("object_start", ParamType::kVec3, "object start, W").range(-10, 10).def_node(YAML::Load("[0,0,0]"));
    s.add("object_velocity", ParamType::kVec3, "object velocity, W").range(-10, 10).def_node(YAML::Load("[0,0,0]"));
    return s;
  }
  void configure(plugin::ConfigureContext& ctx) override {
    const auto& p = ctx.params();
    msg_.part = p.get_string("part");
    msg_.robot = p.get_string("robot");
    msg_.frame = p.get_string("frame");
    const auto v = p.get_doubles("taxels");
    const Vec3 n = p.get_vec3("normal").normalized();
    for (size_t i = 0; i + 2 < v.size(); i += 3) {
      msg_.taxel_ids.push_back(static_cast<int>(i / 3));
      msg_.p_F.emplace_back(v[i], v[i + 1], v[i + 2]);
      msg_.n_F.push_back(n);
      msg_.activation.push_back(0.0);
    }
    window_ = p.get_string("mode") == "window";
    a_ = p.get_double("activation");
    t_on_ = p.get_double("t_on");
    t_off_ = p.get_double("t_off");
    p0_ = p.get_vec3("object_start");
    v_ = p.get_vec3("object_velocity");
    pub_ = ctx.bus().advertise<msgs::TaxelActivations>("pps/" + msg_.part + "/activations");
  }
  void post_step(plugin::PostStepContext& ctx) override {
    const double t = ctx.t();
    const Pose X_WF = ctx.world().frame_pose(msg_.robot, msg_.frame);
    const Vec3 p_S = p0_ + v_ * t;
    for (size_t i = 0; i < msg_.p_F.size(); ++i) {
      if (window_) {
        msg_.activation[i] = (t >= t_on_ && t < t_off_) ? a_ : 0.0;
        continue;
      }
      const Vec3 p_T = X_WF * msg_.p_F[i];
      const Vec3 n_W = X_WF.linear() * msg_.n_F[i];
      const Vec3 v_T = ctx.world().point_velocity(msg_.robot, msg_.frame, msg_.p_F[i]);
      const Vec3 s = p_S - p_T;
      const double approach = -(v_ - v_T).dot(s.normalized());
      const double ttc = approach > 1e-9 ? s.norm() / approach : 1e9;
      const bool in_rf = s.dot(n_W) > 0 && s.norm() < 0.2;
      msg_.activation[i] = (in_rf && ttc <= 3.0) ? 1.0 - s.norm() / 0.2 : 0.0;
    }
    pub_.publish(msg_);
  }

 private:
  msgs::TaxelActivations msg_;
  bool window_ = true;
  double a_ = 0.8, t_on_ = 0.2, t_off_ = 0.7;
  Vec3 p0_ = Vec3::Zero(), v_ = Vec3::Zero();
  bus::Publisher<msgs::TaxelActivations> pub_;
};
PERISKIN_PLUGIN(SyntheticActivations, "test_synthetic_activations", "test: synthetic PPS activations")

// Three taxels on the left forearm's -z side of getH(7) (facing up in the home posture),
// normal -z.
const char* kTaxels = "[0, -0.05, -0.03, 0, -0.07, -0.03, 0, -0.09, -0.03]";
const Vec3 kP_F(0, -0.07, -0.03);
const Vec3 kN_F(0, 0, -1);

std::string world_text(const std::string& controller_params, const std::string& source_params,
                       double duration = 4.0) {
  return "name: controller_test\nseed: 3\nduration: " + std::to_string(duration) +
         "\nrobots:\n  - name: icub\n    urdf: " + (source_dir() / "robots/icub/icub.urdf").string() +
         "\n    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 0.7854,"
         " r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854}\n"
         "plugins:\n  - type: test_synthetic_activations\n    name: source\n    rate_hz: 50\n"
         "    params: {part: l_forearm, frame: l_forearm_dh_frame, taxels: " + std::string(kTaxels) +
         ", normal: [0, 0, -1], " + source_params + "}\n"
         "  - type: controller\n    name: ctl\n    params: {parts: [l_forearm]" +
         (controller_params.empty() ? "" : ", " + controller_params) + "}\n";
}

world::WorldSpec load(const std::string& text, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "periskin_controller_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return world::load_world_file(file);
}

struct Trace {
  std::vector<double> t;
  std::vector<Vec3> p_W;          // the controlled point P (fixed in F at kP_F)
  std::vector<Eigen::VectorXd> q;
};

Trace run(runner::Simulation& sim, double duration) {
  Trace tr;
  const auto& w = sim.world();
  const int steps = static_cast<int>(std::lround(duration / w.time_step()));
  for (int k = 0; k < steps; ++k) {
    sim.step();
    tr.t.push_back(w.time());
    tr.p_W.push_back(w.frame_pose("icub", "l_forearm_dh_frame") * kP_F);
    tr.q.push_back(sim.world().robot("icub").joint_positions());
  }
  return tr;
}

size_t at(const Trace& tr, double t) {
  return static_cast<size_t>(std::lower_bound(tr.t.begin(), tr.t.end(), t - 1e-9) - tr.t.begin());
}

double max_arm_deviation(const Trace& tr, const runner::Simulation& sim) {
  double m = 0.0;
  for (const auto& q : tr.q) m = std::max(m, (q - tr.q.front()).cwiseAbs().maxCoeff());
  (void)sim;
  return m;
}

TEST(controller, ActivationTargetIsTheWeightedMeanOfAboveThresholdTaxels) {
  msgs::TaxelActivations m;
  m.activation = {0.2, 0.5, 1.0};
  m.p_F = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  m.n_F = {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(1, 0, 0)};
  const auto a = plugins::activation_target(m, 0.4);
  ASSERT_TRUE(a.valid);
  EXPECT_EQ(a.taxels, 2);
  EXPECT_TRUE(a.p_F.isApprox(Vec3(0.5 / 1.5, 1.0 / 1.5, 0)));
  EXPECT_TRUE(a.n_F.isApprox(Vec3(1.0, 0, 0.5).normalized()));
  EXPECT_DOUBLE_EQ(a.max_activation, 1.0);
  EXPECT_FALSE(plugins::activation_target(m, 1.0).valid);  // strictly above the threshold
  m.p_F.pop_back();
  EXPECT_THROW(plugins::activation_target(m, 0.4), core::InputError);
}

// Avoidance: P moves along -N at 0.1 m/s while activated (plus the persistence time), then
// holds, then returns home after the idle time.
TEST(controller, AvoidanceMovesAlongMinusNAndReturnsHome) {
  runner::Simulation sim(load(world_text("", "mode: window"), "avoid"), "/tmp/periskin_controller_test/out");
  const Pose X_WF0 = sim.world().frame_pose("icub", "l_forearm_dh_frame");
  const Vec3 n_W = X_WF0.linear() * kN_F;
  auto state = sim.bus().subscribe<msgs::ControllerState>("controller/ctl/state");
  const Trace tr = run(sim, 4.0);
  // Active from the first activations (t = 0.2 s, seen at the next tick) to 0.3 s after the
  // last (t_off = 0.7 s): P moves at 0.1 m/s along -N (N refreshed at every event, frozen
  // for the persistence time), away from the initial normal.
  const size_t a = at(tr, 0.35), b = at(tr, 0.85);
  const Vec3 d = tr.p_W[b] - tr.p_W[a];
  const double speed = d.norm() / (tr.t[b] - tr.t[a]);
  EXPECT_NEAR(speed, 0.10, 0.01) << "speed " << speed;
  RecordProperty("avoid_speed_mps", std::to_string(speed));
  RecordProperty("avoid_direction_dot_minus_n0", std::to_string(d.normalized().dot(-n_W)));
  EXPECT_GT(d.normalized().dot(-n_W), 0.85) << "direction " << d.normalized().transpose();
  int checked = 0;
  for (const auto& e : state.take()) {
    const double t = e.stamp.t;
    if (!e.msg->active || t < 0.3 || t > 0.95) continue;
    const size_t i = at(tr, t);
    const Vec3 v = (tr.p_W[i + 5] - tr.p_W[i - 5]) / (tr.t[i + 5] - tr.t[i - 5]);
    EXPECT_GT(v.normalized().dot(-e.msg->n_W), 0.95) << "t " << t;
    EXPECT_NEAR(v.norm(), 0.10, 0.01) << "t " << t;
    EXPECT_GT(e.msg->v_W.normalized().dot(-e.msg->n_W), 1 - 1e-9);
    ++checked;
  }
  EXPECT_GT(checked, 500);
  // Holding after the persistence time (t_off + 0.3 s = 1.0 s): P still until the idle time.
  const Vec3 p_hold = tr.p_W[at(tr, 1.1)];
  EXPECT_LT((tr.p_W[at(tr, 1.6)] - p_hold).norm(), 2e-3);
  // Idle 1.0 s after the last event (0.7 s) -> home by 1.7 + 0.9 s (+ settling).
  const Eigen::VectorXd& q_home = tr.q.front();
  EXPECT_LT((tr.q[at(tr, 3.9)] - q_home).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT((tr.p_W[at(tr, 3.9)] - tr.p_W.front()).norm(), 3e-3);
  RecordProperty("home_error_rad", std::to_string((tr.q[at(tr, 3.9)] - q_home).cwiseAbs().maxCoeff()));
  RecordProperty("home_error_m", std::to_string((tr.p_W[at(tr, 3.9)] - tr.p_W.front()).norm()));
  const auto s = sim.summary()["plugins"]["ctl"];
  EXPECT_EQ(s["approaches_handled"].get<int>(), 1) << s.dump();
  EXPECT_NEAR(s["time_active_s"].get<double>(), 0.8, 0.05) << s.dump();
  EXPECT_EQ(s["chains"]["l_forearm"]["home_returns"].get<int>(), 1);
  EXPECT_TRUE(s["chains"]["l_forearm"]["joint_ranges"].contains("l_elbow"));
  EXPECT_TRUE(s["chains"]["l_forearm"]["end_effector_ranges_root"].contains("l_hand_dh_frame"));
}

TEST(controller, ReachingMovesAlongPlusN) {
  runner::Simulation sim(load(world_text("behaviour: reach", "mode: window"), "reach"),
                         "/tmp/periskin_controller_test/out");
  const Vec3 n_W = sim.world().frame_pose("icub", "l_forearm_dh_frame").linear() * kN_F;
  auto state = sim.bus().subscribe<msgs::ControllerState>("controller/ctl/state");
  const Trace tr = run(sim, 1.0);
  const size_t a = at(tr, 0.35), b = at(tr, 0.85);
  const Vec3 d = tr.p_W[b] - tr.p_W[a];
  EXPECT_NEAR(d.norm() / (tr.t[b] - tr.t[a]), 0.10, 0.01);
  RecordProperty("reach_speed_mps", std::to_string(d.norm() / (tr.t[b] - tr.t[a])));
  EXPECT_GT(d.normalized().dot(n_W), 0.85);
  // The published state: active, commanded speed 0.1 m/s along +N.
  bool saw_active = false;
  for (const auto& e : state.take()) {
    if (!e.msg->active) continue;
    saw_active = true;
    EXPECT_NEAR(e.msg->v_W.norm(), 0.10, 1e-9);
    EXPECT_GT(e.msg->v_W.normalized().dot(e.msg->n_W), 0.999);
    EXPECT_EQ(e.msg->part, "l_forearm");
    EXPECT_EQ(e.msg->taxels, 3);
  }
  EXPECT_TRUE(saw_active);
}

// Static and receding objects: TTC infinite or negative, activations 0 -> no movement.
TEST(controller, StaticOrRecedingObjectTriggersNoMovement) {
  for (const std::string src :
       {"mode: object, object_start: [0, 0, 0], object_velocity: [0, 0, 0]",
        "mode: object, object_start: [0, 0, 0], object_velocity: [0, 0, 0.1]"}) {
    runner::Simulation sim0(load(world_text("", "mode: window, t_on: 100"), "probe"),
                            "/tmp/periskin_controller_test/out");
    const Pose X_WF = sim0.world().frame_pose("icub", "l_forearm_dh_frame");
    const Vec3 above = X_WF * (kP_F + 0.08 * kN_F);
    std::string text = src;
    const std::string pos = "[" + std::to_string(above.x()) + ", " + std::to_string(above.y()) +
                            ", " + std::to_string(above.z()) + "]";
    text.replace(text.find("[0, 0, 0]"), 9, pos);
    if (text.find("0.1]") != std::string::npos) {
      const Vec3 v = X_WF.linear() * (0.1 * kN_F);  // moving away along the normal
      text.replace(text.find("[0, 0, 0.1]"), 11,
                   "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) + "]");
    }
    runner::Simulation sim(load(world_text("", text), "static"), "/tmp/periskin_controller_test/out");
    const Trace tr = run(sim, 1.5);
    EXPECT_LT(max_arm_deviation(tr, sim), 2e-3) << text;
    EXPECT_EQ(sim.summary()["plugins"]["ctl"]["approaches_handled"].get<int>(), 0) << text;
  }
  // The same virtual object approaching does trigger the controller (the source is live).
  runner::Simulation sim0(load(world_text("", "mode: window, t_on: 100"), "probe"),
                          "/tmp/periskin_controller_test/out");
  const Pose X_WF = sim0.world().frame_pose("icub", "l_forearm_dh_frame");
  const Vec3 start = X_WF * (kP_F + 0.15 * kN_F);
  const Vec3 v = X_WF.linear() * (-0.1 * kN_F);
  auto vec = [](const Vec3& x) {
    return "[" + std::to_string(x.x()) + ", " + std::to_string(x.y()) + ", " + std::to_string(x.z()) + "]";
  };
  runner::Simulation sim(load(world_text("", "mode: object, object_start: " + vec(start) +
                                                 ", object_velocity: " + vec(v)),
                              "approach"),
                         "/tmp/periskin_controller_test/out");
  const Trace tr = run(sim, 1.5);
  EXPECT_GT(max_arm_deviation(tr, sim), 0.02);
  EXPECT_GE(sim.summary()["plugins"]["ctl"]["approaches_handled"].get<int>(), 1);
}

TEST(controller, BehaviourSwitchesAtRunTimeThroughTheBus) {
  runner::Simulation sim(load(world_text("behaviour: off", "mode: window, t_on: 0.2, t_off: 1.5"), "switch"),
                         "/tmp/periskin_controller_test/out");
  const Vec3 n_W = sim.world().frame_pose("icub", "l_forearm_dh_frame").linear() * kN_F;
  auto cmd = sim.bus().advertise<msgs::ControllerBehaviour>("controller/ctl/behaviour");
  Trace a = run(sim, 0.6);  // off: activations ignored
  EXPECT_LT(max_arm_deviation(a, sim), 2e-3);
  cmd.publish({"reach"});
  cmd.publish({"nonsense"});  // ignored, counted
  Trace b = run(sim, 0.5);
  const Vec3 d = b.p_W.back() - b.p_W[at(b, 0.7)];
  EXPECT_GT(d.norm(), 0.02);
  EXPECT_GT(d.normalized().dot(n_W), 0.85);
  const auto s = sim.summary()["plugins"]["ctl"];
  EXPECT_EQ(s["behaviour"], "reach");
  EXPECT_EQ(s["behaviour_switches"].get<int>(), 1);
  EXPECT_EQ(s["bad_commands"].get<int>(), 1);
}

// P never leaves the 0.2 m sphere around its home position.
TEST(controller, StaysWithinTheWorkspaceSphere) {
  runner::Simulation sim(load(world_text("", "mode: window, t_on: 0.1, t_off: 4.0"), "sphere"),
                         "/tmp/periskin_controller_test/out");
  const Trace tr = run(sim, 3.5);
  double dmax = 0.0;
  for (const auto& p : tr.p_W) dmax = std::max(dmax, (p - tr.p_W.front()).norm());
  EXPECT_LT(dmax, 0.2 + 0.01);
  RecordProperty("max_distance_from_home_m", std::to_string(dmax));
  const auto s = sim.summary()["plugins"]["ctl"]["chains"]["l_forearm"];
  EXPECT_GT(dmax, 0.05) << s.dump();
}

// Motor equivalence: one controller for the left forearm and the right palm; activations on
// the right palm move the right arm (the part's frame picks the chain), the left arm stays.
TEST(controller, AnyPartOfEitherArmDrivesItsOwnChain) {
  std::string text = world_text("behaviour: reach", "mode: window");
  text.replace(text.find("parts: [l_forearm]"), std::string("parts: [l_forearm]").size(),
               "parts: [l_forearm, r_hand]");
  text.replace(text.find("part: l_forearm, frame: l_forearm_dh_frame, taxels: " + std::string(kTaxels)),
               std::string("part: l_forearm, frame: l_forearm_dh_frame, taxels: ").size() +
                   std::string(kTaxels).size(),
               "part: r_hand, frame: r_hand_dh_frame, taxels: [-0.02, -0.01, 0, -0.02, 0.01, 0, -0.035, 0, 0]");
  text.replace(text.find("normal: [0, 0, -1]"), std::string("normal: [0, 0, -1]").size(), "normal: [0, 0, 1]");
  runner::Simulation sim(load(text, "equivalence"), "/tmp/periskin_controller_test/out");
  auto& w = sim.world();
  const Vec3 p_F(-0.025, 0, 0);
  const Vec3 n_W = w.frame_pose("icub", "r_hand_dh_frame").linear() * Vec3::UnitZ();
  const Vec3 palm0 = w.frame_pose("icub", "r_hand_dh_frame") * p_F;
  const Vec3 forearm0 = w.frame_pose("icub", "l_forearm_dh_frame") * kP_F;
  for (int k = 0; k < 800; ++k) sim.step();
  const Vec3 d = w.frame_pose("icub", "r_hand_dh_frame") * p_F - palm0;
  EXPECT_GT(d.norm(), 0.03);
  EXPECT_GT(d.normalized().dot(n_W), 0.85);
  EXPECT_LT((w.frame_pose("icub", "l_forearm_dh_frame") * kP_F - forearm0).norm(), 1e-3);
  const auto s = sim.summary()["plugins"]["ctl"]["chains"];
  EXPECT_TRUE(s.contains("l_forearm")) << s.dump();
  EXPECT_TRUE(s.contains("r_hand")) << s.dump();
  EXPECT_EQ(s["r_hand"]["approaches_handled"].get<int>(), 1);
  EXPECT_EQ(s["l_forearm"]["approaches_handled"].get<int>(), 0);
  EXPECT_TRUE(s["r_hand"]["joint_ranges"].contains("r_wrist_yaw"));
  EXPECT_FALSE(s["r_hand"]["joint_ranges"].contains("l_elbow"));
}

// With the torso among the dofs both arms share joints: one chain group, one command.
TEST(controller, TorsoJoinsBothArmsIntoOneGroup) {
  std::string text = world_text("dofs: [arm, torso]", "mode: window");
  text.replace(text.find("parts: [l_forearm]"), std::string("parts: [l_forearm]").size(),
               "parts: [l_forearm, r_hand]");
  runner::Simulation sim(load(text, "torso"), "/tmp/periskin_controller_test/out");
  for (int k = 0; k < 600; ++k) sim.step();
  const auto s = sim.summary()["plugins"]["ctl"]["chains"];
  ASSERT_TRUE(s.contains("l_forearm+r_hand")) << s.dump();
  EXPECT_TRUE(s["l_forearm+r_hand"]["joint_ranges"].contains("torso_pitch"));
  EXPECT_GT(s["l_forearm+r_hand"]["time_active_s"].get<double>(), 0.2);
}

TEST(controller, BadParametersAreNamed) {
  struct Case {
    std::string params, field;
  };
  for (const auto& c : std::vector<Case>{{"parts: [l_elbow_skin]", "parts"},
                                         {"parts: [l_forearm], frames: [no_such_frame]", "frames"},
                                         {"parts: [l_forearm], speed: -0.1", "speed"},
                                         {"parts: [l_forearm], speed: 0", "speed"},
                                         {"parts: [l_forearm], threshold: 1.5", "threshold"},
                                         {"parts: [l_forearm], threshold: -0.1", "threshold"},
                                         {"parts: [l_forearm], dofs: [no_joint]", "dofs"},
                                         {"parts: [l_forearm], dofs: [r_elbow]", "dofs"},
                                         {"parts: [l_forearm], robot: nao", "robot"},
                                         {"parts: [l_forearm], behaviour: flee", "behaviour"}}) {
    std::string text = world_text("", "mode: window");
    text.replace(text.find("parts: [l_forearm]"), std::string("parts: [l_forearm]").size(), c.params);
    try {
      runner::Simulation sim(load(text, "bad"), "/tmp/periskin_controller_test/out");
      ADD_FAILURE() << "no error for " << c.params;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos) << c.params << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace periskin::test
