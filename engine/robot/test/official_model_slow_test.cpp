// The official iCub model in Bullet: 2 s at 1 ms with the legs locked and every other joint
// holding position (motors and PD torques), and position/velocity control of an arm.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "engine/robot/multibody_world.h"
#include "engine/robot/sim_robot.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

constexpr double kDeg = M_PI / 180;

const RobotModel& official_model() {
  static const RobotModel model = load_robot_model(
      test::shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf",
      {{test::shared_dir() / "reference"}});
  return model;
}

std::vector<std::string> leg_joints(const RobotModel& m) {
  std::vector<std::string> legs;
  for (const auto& j : m.joints) {
    if (!j.is_movable()) continue;
    for (const char* part : {"hip", "knee", "ankle"}) {
      if (j.name.find(part) != std::string::npos) legs.push_back(j.name);
    }
  }
  return legs;
}

SimRobotOptions official_options(ControlMode mode) {
  SimRobotOptions o;
  o.control_mode = mode;
  o.locked_joints = leg_joints(official_model());
  return o;
}

class OfficialHold : public ::testing::TestWithParam<ControlMode> {};

TEST_P(OfficialHold, HoldsPostureFor2sWithLegsLocked) {
  PERISKIN_REQUIRE_SHARED();
  const RobotModel& m = official_model();
  EXPECT_EQ(leg_joints(m).size(), 12u);
  MultibodyWorld w;
  const auto t0 = std::chrono::steady_clock::now();
  SimRobot r(m, w.world(), official_options(GetParam()));
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::vector<Pose> start = r.link_poses();
  const auto t1 = std::chrono::steady_clock::now();
  double worst = 0;
  for (int step = 0; step < 2000; ++step) {
    r.pre_step(0.001);
    w.step(0.001);
    if (step % 100 == 99) {
      const std::vector<Pose> now = r.link_poses();
      for (std::size_t b = 0; b < now.size(); ++b) {
        ASSERT_TRUE(now[b].matrix().allFinite()) << m.links[b].name << " at step " << step;
        worst = std::max(worst, (now[b].translation() - start[b].translation()).norm());
      }
    }
  }
  const double sim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  EXPECT_TRUE(r.joint_positions().allFinite());
  EXPECT_LT(worst, 0.01) << "largest link displacement " << worst << " m";
  std::cout << "official model, " << (GetParam() == ControlMode::kMotor ? "motors" : "PD torques")
            << ": build " << build_s << " s, 2 s simulated in " << sim_s
            << " s, largest link displacement " << worst * 1000 << " mm\n";
}

INSTANTIATE_TEST_SUITE_P(Modes, OfficialHold,
                         ::testing::Values(ControlMode::kMotor, ControlMode::kPdTorque),
                         [](const auto& info) {
                           return info.param == ControlMode::kMotor ? "Motor" : "PdTorque";
                         });

class OfficialArm : public ::testing::TestWithParam<ControlMode> {};

TEST_P(OfficialArm, PositionStepsAndVelocityTracking) {
  PERISKIN_REQUIRE_SHARED();
  MultibodyWorld w;
  SimRobot r(official_model(), w.world(), official_options(GetParam()));
  const Kinematics& k = r.kinematics();
  // Step targets on the left arm, held under gravity.
  const std::vector<std::pair<std::string, double>> steps{
      {"l_shoulder_pitch", -0.6}, {"l_shoulder_roll", 0.5}, {"l_shoulder_yaw", 0.3},
      {"l_elbow", 1.0}, {"torso_pitch", 0.2}, {"neck_pitch", -0.3}};
  for (const auto& [joint, q] : steps) r.set_position_target(k.dof_index(joint), q);
  for (int i = 0; i < 1500; ++i) {
    r.pre_step(0.001);
    w.step(0.001);
  }
  for (const auto& [joint, q] : steps) {
    EXPECT_NEAR(r.joint_positions()[k.dof_index(joint)], q, 0.5 * kDeg) << joint;
  }
  // Constant velocity of the right elbow.
  const int elbow = k.dof_index("r_elbow");
  const double speed = 0.4;
  r.set_velocity_target(elbow, speed);
  for (int i = 0; i < 200; ++i) {
    r.pre_step(0.001);
    w.step(0.001);
  }
  const double q0 = r.joint_positions()[elbow];
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    r.pre_step(0.001);
    w.step(0.001);
    if (i % 50 == 49) worst = std::max(worst, std::abs(r.joint_velocities()[elbow] - speed) / speed);
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(r.joint_positions()[elbow] - q0, speed * 1.0, 0.05 * speed);
  for (const auto& [joint, q] : steps) {
    EXPECT_NEAR(r.joint_positions()[k.dof_index(joint)], q, 0.5 * kDeg) << joint << " (held)";
  }
}

INSTANTIATE_TEST_SUITE_P(Modes, OfficialArm,
                         ::testing::Values(ControlMode::kMotor, ControlMode::kPdTorque),
                         [](const auto& info) {
                           return info.param == ControlMode::kMotor ? "Motor" : "PdTorque";
                         });

}  // namespace
}  // namespace periskin::robot
