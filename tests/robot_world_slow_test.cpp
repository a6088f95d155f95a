// Robots inside a world: worlds/icub_pose.yaml holds the posture under gravity and tracks
// its scripted trajectory; robot links are bodies with poses and velocities; joint states
// reach the bus.
#include <gtest/gtest.h>

#include "engine/bus/msgs/joint_states.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

TEST(RobotWorld, IcubPoseHoldsAndTracksItsTrajectory) {
  world::WorldSpec spec = world::load_world_file(source_dir() / "worlds/icub_pose.yaml");
  runner::Simulation sim(std::move(spec), "/tmp/periskin_robot_world");
  auto joints = sim.bus().subscribe<msgs::JointStates>("robot/icub/joints");
  const robot::SimRobot& icub = sim.world().robot("icub");
  const int torso = icub.kinematics().dof_index("torso_pitch");
  const int neck = icub.kinematics().dof_index("neck_pitch");
  const int elbow = icub.kinematics().dof_index("l_elbow");
  double max_torso_drift = 0.0, max_neck_drift = 0.0, elbow_max = -10.0;
  for (int k = 0; k <= 3000; ++k) {  // 3001 steps: ground_truth publishes in the last
    sim.step();
    const Eigen::VectorXd q = icub.joint_positions();
    ASSERT_TRUE(q.allFinite());
    max_torso_drift = std::max(max_torso_drift, std::abs(q[torso]));
    max_neck_drift = std::max(max_neck_drift, std::abs(q[neck]));
    elbow_max = std::max(elbow_max, q[elbow]);
  }
  // Joints without a trajectory hold their initial position against gravity.
  EXPECT_LT(max_torso_drift, 0.5 * M_PI / 180);
  EXPECT_LT(max_neck_drift, 0.5 * M_PI / 180);
  // The left elbow went up to its 1.4 rad waypoint at t = 1.5 s.
  EXPECT_NEAR(elbow_max, 1.4, 0.5 * M_PI / 180);
  const auto summary = sim.summary();
  EXPECT_LT(summary["plugins"]["arms"]["max_error_rad"].get<double>(), 0.5 * M_PI / 180);
  // 50 Hz joint states with the robot's dof names.
  const auto msgs = joints.take();
  ASSERT_EQ(msgs.size(), 151u);
  EXPECT_EQ(msgs.back()->names.size(), static_cast<size_t>(icub.num_dofs()));
  EXPECT_NEAR(msgs.back()->q[elbow], icub.joint_positions()[elbow], 1e-12);
}

TEST(RobotWorld, LinksAreBodiesWithPosesAndVelocities) {
  world::WorldSpec spec = world::load_world_file(source_dir() / "worlds/icub_pose.yaml");
  spec.plugins.clear();
  runner::Simulation sim(std::move(spec), "/tmp/periskin_robot_world");
  auto& w = sim.world();
  auto& icub = w.robot("icub");
  const auto hand = w.find("icub/l_hand");
  ASSERT_TRUE(hand.has_value());
  EXPECT_EQ(w.info(*hand).kind, world::BodyKind::kRobotLink);
  EXPECT_TRUE(w.pose(*hand).isApprox(w.frame_pose("icub", "l_hand"), 1e-12));
  // Spin the elbow: the hand's velocity is that of the kinematics, v = J q'.
  icub.set_velocity_target(icub.kinematics().dof_index("l_elbow"), 0.5);
  for (int k = 0; k < 200; ++k) sim.step();
  const Vec3 p0 = w.frame_pose("icub", "l_hand_dh_frame").translation();
  const Vec3 v = w.point_velocity("icub", "l_hand_dh_frame", Vec3::Zero());
  sim.step();
  const Vec3 p1 = w.frame_pose("icub", "l_hand_dh_frame").translation();
  EXPECT_GT(v.norm(), 0.05);
  EXPECT_LT(((p1 - p0) / 0.001 - v).norm(), 0.02 * v.norm());
}

TEST(RobotWorld, BadRobotEntriesAreNamed) {
  world::WorldSpec spec = world::load_world_file(source_dir() / "worlds/icub_pose.yaml");
  spec.robots[0].initial_joints["no_such_joint"] = 0.1;
  try {
    runner::Simulation sim(std::move(spec), "/tmp/periskin_robot_world");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("robots[0] (icub)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("no_such_joint"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace periskin::test

namespace periskin::test {
namespace {

TEST(RobotWorld, StimulusFramesMakeRobotPointsStimuli) {
  world::WorldSpec spec = world::load_world_file(source_dir() / "worlds/icub_pose.yaml");
  spec.plugins.clear();
  spec.robots[0].stimulus_frames.push_back({"r_hand_index_tip", 0.008});
  runner::Simulation sim(std::move(spec), "/tmp/periskin_robot_world");
  auto& w = sim.world();
  const auto id = w.find("icub/r_hand_index");
  ASSERT_TRUE(id.has_value());
  const auto& info = w.info(*id);
  EXPECT_TRUE(info.stimulus);
  EXPECT_EQ(info.shape.type, world::ShapeType::kSphere);
  EXPECT_DOUBLE_EQ(info.shape.radius, 0.008);
  // The sphere sits exactly at the fingertip frame.
  EXPECT_TRUE((w.pose(*id) * info.X_BS).isApprox(w.frame_pose("icub", "r_hand_index_tip"), 1e-9));

  world::WorldSpec bad = world::load_world_file(source_dir() / "worlds/icub_pose.yaml");
  bad.plugins.clear();
  bad.robots[0].stimulus_frames.push_back({"no_such_frame", 0.008});
  try {
    runner::Simulation s2(std::move(bad), "/tmp/periskin_robot_world");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'no_such_frame' is not a frame of robot 'icub'"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace periskin::test
