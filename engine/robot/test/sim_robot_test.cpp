// Tests of SimRobot on the fixture arm: Bullet poses agree with Kinematics, position and
// velocity control (motors and PD torques), limits, locks, collider lookup.
#ifndef BT_USE_DOUBLE_PRECISION
#define BT_USE_DOUBLE_PRECISION 1  // Bullet is the double-precision build
#endif
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/core/error.h"
#include "engine/robot/multibody_world.h"
#include "engine/robot/sim_robot.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {

// Readable parameter names in test listings.
inline void PrintTo(ControlMode mode, std::ostream* os) {
  *os << (mode == ControlMode::kMotor ? "motor" : "pd_torque");
}

namespace {

constexpr double kDeg = M_PI / 180;

RobotModel arm() {
  return load_robot_model(test::source_dir() / "engine/robot/test/fixtures/arm.urdf",
                          {{test::source_dir() / "engine/robot"}});
}

void run(MultibodyWorld& w, SimRobot& r, double seconds, double dt = 0.001) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) {
    r.pre_step(dt);
    w.step(dt);
  }
}

TEST(SimRobot, PosesAgreeWithKinematicsAndColliders) {
  MultibodyWorld w;
  SimRobot r(arm(), w.world());
  EXPECT_EQ(r.num_dofs(), 4);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd q(4);
    q << 2 * u(rng), 1.5 * u(rng), 0.05 + 0.05 * u(rng), 3 * u(rng);
    r.reset_joint_positions(q);
    EXPECT_TRUE(r.joint_positions().isApprox(q, 1e-12));
    const Pose X_WR = r.root_pose();
    EXPECT_TRUE(X_WR.isApprox(r.model().X_WR, 1e-12));
    const auto X_WL = r.link_poses();
    for (std::size_t b = 0; b < X_WL.size(); ++b) {
      const Pose expected = X_WR * r.kinematics().frame_pose(q, r.model().links[b].name);
      EXPECT_TRUE(X_WL[b].isApprox(expected, 1e-9)) << r.model().links[b].name;
    }
    // Bullet's own link transforms (collider at the body's centre of mass) agree.
    for (std::size_t b = 0; b < X_WL.size(); ++b) {
      const btCollisionObject* co = r.collision_object(static_cast<int>(b));
      ASSERT_NE(co, nullptr);
      const btVector3 p = co->getWorldTransform().getOrigin();
      const Vec3 com = X_WL[b] * r.model().links[b].inertial.p_LCm;
      EXPECT_LT((Vec3(p.x(), p.y(), p.z()) - com).norm(), 1e-9) << r.model().links[b].name;
      const auto ref = SimRobot::find_link(co);
      ASSERT_TRUE(ref.has_value());
      EXPECT_EQ(ref->robot, &r);
      EXPECT_EQ(ref->link, static_cast<int>(b));
      EXPECT_EQ(*ref->link_name, r.model().links[b].name);
    }
    const Pose X_WT = r.frame_pose("tool_frame");
    EXPECT_TRUE(X_WT.isApprox(X_WR * r.kinematics().frame_pose(q, "tool_frame"), 1e-12));
  }
}

class Control : public ::testing::TestWithParam<ControlMode> {};

TEST_P(Control, PositionStepsReachedAndHeldUnderGravity) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.control_mode = GetParam();
  SimRobot r(arm(), w.world(), o);
  Eigen::VectorXd target(4);
  target << 0.7, -0.6, 0.08, 1.2;
  r.set_position_targets(target);
  run(w, r, 1.0);
  Eigen::VectorXd err = r.joint_positions() - target;
  EXPECT_LT(err.head(2).cwiseAbs().maxCoeff(), 0.5 * kDeg) << err.transpose();
  EXPECT_LT(std::abs(err[2]), 0.5e-3);
  EXPECT_LT(std::abs(err[3]), 0.5 * kDeg);
  run(w, r, 1.0);
  err = r.joint_positions() - target;
  EXPECT_LT(err.head(2).cwiseAbs().maxCoeff(), 0.5 * kDeg) << err.transpose();
  EXPECT_LT(r.joint_velocities().norm(), 1e-3);
}

TEST_P(Control, ConstantVelocityTrackedWithin5Percent) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.control_mode = GetParam();
  o.initial_positions = {{"j1", -1.5}, {"j2", 0.0}};
  SimRobot r(arm(), w.world(), o);
  const double speed = 0.5;  // rad/s, j1 sweeps -1.5 .. 0 in 3 s; j2 carries gravity
  r.set_velocity_target(r.kinematics().dof_index("j1"), speed);
  r.set_velocity_target(r.kinematics().dof_index("j2"), -0.3);
  run(w, r, 0.5);  // settle
  const Eigen::VectorXd q0 = r.joint_positions();
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    run(w, r, 0.05);
    const Eigen::VectorXd v = r.joint_velocities();
    worst = std::max(worst, std::abs(v[0] - speed) / speed);
    worst = std::max(worst, std::abs(v[1] + 0.3) / 0.3);
  }
  const Eigen::VectorXd q1 = r.joint_positions();
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR((q1[0] - q0[0]) / 1.0, speed, 0.05 * speed);
  EXPECT_NEAR((q1[1] - q0[1]) / 1.0, -0.3, 0.05 * 0.3);
}

INSTANTIATE_TEST_SUITE_P(Modes, Control,
                         ::testing::Values(ControlMode::kMotor, ControlMode::kPdTorque),
                         [](const auto& info) {
                           return info.param == ControlMode::kMotor ? "Motor" : "PdTorque";
                         });

TEST(SimRobot, GravityCompensationMattersInPdMode) {
  // Without compensation, soft PD gains sag under gravity; with it, they do not.
  double sag[2];
  for (int comp = 0; comp < 2; ++comp) {
    MultibodyWorld w;
    SimRobotOptions o;
    o.control_mode = ControlMode::kPdTorque;
    o.gravity_compensation = comp == 1;
    o.pd_bandwidth_hz = 2;
    SimRobot r(arm(), w.world(), o);
    run(w, r, 2.0);
    sag[comp] = std::abs(r.joint_positions()[r.kinematics().dof_index("j2")]);
  }
  EXPECT_GT(sag[0], 2 * kDeg);
  EXPECT_LT(sag[1], 0.05 * kDeg);
}

TEST(SimRobot, SwitchesModesWhileHolding) {
  MultibodyWorld w;
  SimRobot r(arm(), w.world());
  Eigen::VectorXd target(4);
  target << -0.4, 0.5, 0.02, 0.0;
  r.set_position_targets(target);
  run(w, r, 0.5);
  r.set_control_mode(ControlMode::kPdTorque);
  EXPECT_EQ(r.control_mode(), ControlMode::kPdTorque);
  EXPECT_EQ(w.world().getNumMultiBodyConstraints(), 3);  // limits only (wrist is continuous)
  run(w, r, 0.5);
  EXPECT_LT((r.joint_positions() - target).head(2).cwiseAbs().maxCoeff(), 0.5 * kDeg);
  r.set_control_mode(ControlMode::kMotor);
  EXPECT_EQ(w.world().getNumMultiBodyConstraints(), 7);
  run(w, r, 0.5);
  EXPECT_LT((r.joint_positions() - target).head(2).cwiseAbs().maxCoeff(), 0.5 * kDeg);
}

TEST(SimRobot, JointLimitsEnforced) {
  MultibodyWorld w;
  SimRobot r(arm(), w.world());
  const int j1 = r.kinematics().dof_index("j1");
  r.set_velocity_target(j1, 3.0);  // drives into the upper limit of 2 rad
  run(w, r, 1.5);
  EXPECT_LT(r.joint_positions()[j1], 2.0 + 1 * kDeg);
  EXPECT_GT(r.joint_positions()[j1], 1.9);
}

TEST(SimRobot, LockedJointsStayAndRejectTargets) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.locked_joints = {"j2"};
  o.initial_positions = {{"j2", 0.4}};
  SimRobot r(arm(), w.world(), o);
  const int j2 = r.kinematics().dof_index("j2");
  EXPECT_TRUE(r.is_locked(j2));
  EXPECT_THROW(r.set_position_target(j2, 0.0), core::InputError);
  r.set_position_targets(Eigen::VectorXd::Zero(4));  // skips the locked joint
  run(w, r, 0.5);
  EXPECT_DOUBLE_EQ(r.joint_positions()[j2], 0.4);
  // The locked joint's pose is kept by Bullet.
  const Pose X_WL = r.link_pose(r.model().find_link("link2"));
  const Pose expected = r.root_pose() * r.kinematics().frame_pose(r.joint_positions(), "link2");
  EXPECT_TRUE(X_WL.isApprox(expected, 1e-6));
  const btCollisionObject* co = r.collision_object(r.model().find_link("link3"));
  const btVector3 p = co->getWorldTransform().getOrigin();
  const Vec3 com = r.link_pose(r.model().find_link("link3")) * r.model().links[3].inertial.p_LCm;
  EXPECT_LT((Vec3(p.x(), p.y(), p.z()) - com).norm(), 1e-6);
}

TEST(SimRobot, BadOptionsAreInputErrors) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.locked_joints = {"no_such_joint"};
  EXPECT_THROW(SimRobot(arm(), w.world(), o), core::InputError);
  o.locked_joints.clear();
  o.pd_gains = {{"elbow", {1.0, 0.1}}};
  EXPECT_THROW(SimRobot(arm(), w.world(), o), core::InputError);
  o.pd_gains.clear();
  o.disabled_collision_pairs = {{"link1", "nowhere"}};
  EXPECT_THROW(SimRobot(arm(), w.world(), o), core::InputError);
  // A failed build leaves the world as it was.
  EXPECT_EQ(w.world().getNumMultibodies(), 0);
  EXPECT_EQ(w.world().getNumCollisionObjects(), 0);
  EXPECT_EQ(w.world().getNumMultiBodyConstraints(), 0);
}

TEST(SimRobot, FloatingBaseFallsUnderGravity) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.fixed_base = false;
  SimRobot r(arm(), w.world(), o);
  const double z0 = r.root_pose().translation().z();
  run(w, r, 0.2);
  EXPECT_NEAR(r.root_pose().translation().z(), z0 - 0.5 * 9.81 * 0.04, 0.02);
}

TEST(SimRobot, RemovesItselfFromTheWorld) {
  MultibodyWorld w;
  {
    SimRobot r(arm(), w.world());
    EXPECT_EQ(w.world().getNumMultibodies(), 1);
    EXPECT_GT(w.world().getNumCollisionObjects(), 0);
  }
  EXPECT_EQ(w.world().getNumMultibodies(), 0);
  EXPECT_EQ(w.world().getNumCollisionObjects(), 0);
  EXPECT_EQ(w.world().getNumMultiBodyConstraints(), 0);
}

}  // namespace
}  // namespace periskin::robot
