// IkSolver and point velocity control on robots/icub: reachable targets within 1 mm,
// unreachable ones reported with a reason, relative (two-arm) tasks, joint limits kept.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "engine/core/rng.h"
#include "engine/robot/ik_solver.h"
#include "engine/robot/point_velocity_control.h"
#include "engine/robot/robot_model.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

class IkIcub : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    LoadOptions lo;
    lo.load_visual_meshes = false;
    model_ = new RobotModel(load_robot_model(test::source_dir() / "robots/icub/icub.urdf",
                                             ModelSearchPath{}, lo));
    kin_ = new Kinematics(*model_);
  }
  static void TearDownTestSuite() {
    delete kin_;
    delete model_;
  }
  static std::vector<int> dofs(const std::vector<std::string>& names) {
    std::vector<int> d;
    for (const auto& n : names) d.push_back(kin_->dof_index(n));
    return d;
  }
  static std::vector<int> arm(char side) {
    const std::string s(1, side);
    return dofs({s + "_shoulder_pitch", s + "_shoulder_roll", s + "_shoulder_yaw", s + "_elbow",
                 s + "_wrist_prosup", s + "_wrist_pitch", s + "_wrist_yaw"});
  }
  static Eigen::VectorXd home() {
    return kin_->clamp_to_limits(kin_->configuration({{"l_shoulder_pitch", -0.5236},
                                                      {"l_shoulder_roll", 0.5236},
                                                      {"l_elbow", 0.7854},
                                                      {"r_shoulder_pitch", -0.5236},
                                                      {"r_shoulder_roll", 0.5236},
                                                      {"r_elbow", 0.7854}}));
  }
  static Eigen::VectorXd random_q(core::RngStream& rng) {
    Eigen::VectorXd q = home();
    for (int d = 0; d < kin_->num_dofs(); ++d) q[d] = rng.uniform(kin_->dof_lower()[d], kin_->dof_upper()[d]);
    return q;
  }
  static RobotModel* model_;
  static Kinematics* kin_;
};
RobotModel* IkIcub::model_ = nullptr;
Kinematics* IkIcub::kin_ = nullptr;
using ik_solver = IkIcub;  // lower-case suite name: `ctest -R ik_solver`

TEST_F(ik_solver, ReachesReachableFingertipTargetsWithinOneMillimetre) {
  core::RngStream rng(7);
  IkSolver solver(*kin_);
  double worst = 0.0;
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd q_goal = random_q(rng);
    const Vec3 target = kin_->frame_pose(q_goal, "l_hand_index_tip").translation();
    IkProblem p;
    p.dofs = arm('l');
    p.points.push_back({"l_hand_index_tip", Vec3::Zero(), "", target});
    Eigen::VectorXd q_start = home();
    for (int d = 0; d < kin_->num_dofs(); ++d) {
      if (std::find(p.dofs.begin(), p.dofs.end(), d) == p.dofs.end()) q_start[d] = q_goal[d];
    }
    const IkResult r = solver.solve(p, q_start);
    ASSERT_TRUE(r.success) << r.reason;
    const double err = (kin_->frame_pose(r.q, "l_hand_index_tip").translation() - target).norm();
    EXPECT_LT(err, 1e-3);
    worst = std::max(worst, err);
    for (int d = 0; d < kin_->num_dofs(); ++d) {
      EXPECT_GE(r.q[d], kin_->dof_lower()[d] - 1e-12);
      EXPECT_LE(r.q[d], kin_->dof_upper()[d] + 1e-12);
    }
  }
  RecordProperty("worst_error_m", std::to_string(worst));
}

TEST_F(ik_solver, ReachesPositionAndNormal) {
  core::RngStream rng(11);
  IkSolver solver(*kin_);
  for (int i = 0; i < 10; ++i) {
    const Eigen::VectorXd q_goal = random_q(rng);
    const Pose X = kin_->frame_pose(q_goal, "r_hand_dh_frame");
    IkProblem p;
    p.dofs = arm('r');
    p.points.push_back({"r_hand_dh_frame", Vec3::Zero(), "", X.translation()});
    IkAxisTask axis;
    axis.frame_a = "r_hand_dh_frame";
    axis.a_A = Vec3::UnitZ();
    axis.d_B = X.linear().col(2);
    axis.tolerance_rad = 1.0 * M_PI / 180;
    p.axes.push_back(axis);
    Eigen::VectorXd q_start = q_goal;
    for (int d : p.dofs) q_start[d] = home()[d];
    const IkResult r = solver.solve(p, q_start);
    ASSERT_TRUE(r.success) << r.reason;
    const Pose Xr = kin_->frame_pose(r.q, "r_hand_dh_frame");
    EXPECT_LT((Xr.translation() - X.translation()).norm(), 1e-3);
    EXPECT_GT(Xr.linear().col(2).dot(X.linear().col(2)), std::cos(1.0 * M_PI / 180));
  }
}

TEST_F(ik_solver, ReportsAnUnreachableTarget) {
  IkSolver solver(*kin_);
  IkProblem p;
  p.dofs = arm('l');
  p.points.push_back({"l_hand_index_tip", Vec3::Zero(), "", Vec3(-1.0, -0.3, 0.2)});
  IkOptions o;
  o.restarts = 3;
  const IkResult r = solver.solve(p, home(), o);
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.position_error_m, 0.4);
  EXPECT_NE(r.reason.find("out of reach"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("l_hand_index_tip"), std::string::npos) << r.reason;
}

TEST_F(ik_solver, RejectsBadProblems) {
  IkSolver solver(*kin_);
  IkProblem p;
  p.dofs = arm('l');
  p.points.push_back({"no_such_frame", Vec3::Zero(), "", Vec3::Zero()});
  EXPECT_THROW(solver.solve(p, home()), core::InputError);
  p.points[0].frame_a = "l_hand";
  p.dofs = {99};
  EXPECT_THROW(solver.solve(p, home()), core::InputError);
  p.dofs = {};
  EXPECT_THROW(solver.solve(p, home()), core::InputError);
}

// Double touch: the right index fingertip on a point of the left forearm, finger along
// minus the surface normal, solved over both arms.
TEST_F(ik_solver, TwoArmRelativeTaskTouchesTheForearm) {
  IkSolver solver(*kin_);
  std::vector<int> both = arm('l');
  const auto right = arm('r');
  both.insert(both.end(), right.begin(), right.end());
  int solved = 0;
  for (double y : {-0.04, -0.07, -0.10}) {
    const double th = M_PI / 2;  // a taxel on the forearm surface, normal +z of getH(7)
    const Vec3 n(std::cos(th), 0, std::sin(th));
    const Vec3 p_F = Vec3(0, y, 0.007) + 0.037 * n;
    IkProblem p;
    p.dofs = both;
    p.points.push_back({"r_hand_index_tip", Vec3::Zero(), "l_forearm_dh_frame", p_F});
    IkAxisTask axis;
    axis.frame_a = "r_hand_index_tip";
    axis.a_A = Vec3::UnitX();
    axis.frame_b = "l_forearm_dh_frame";
    axis.d_B = -n;
    axis.tolerance_rad = 20.0 * M_PI / 180;
    p.axes.push_back(axis);
    p.q_rest = home();
    p.posture_weight = 0.1;
    const IkResult r = solver.solve(p, home());
    if (!r.success) {
      ADD_FAILURE() << "y " << y << ": " << r.reason;
      continue;
    }
    ++solved;
    const Vec3 tip = kin_->frame_pose(r.q, "r_hand_index_tip").translation();
    const Vec3 taxel = kin_->frame_pose(r.q, "l_forearm_dh_frame") * p_F;
    EXPECT_LT((tip - taxel).norm(), 1e-3);
  }
  EXPECT_EQ(solved, 3);
}

TEST(point_velocity_control, MovesThePointAtTheCommandedVelocity) {
  LoadOptions lo;
  lo.load_visual_meshes = false;
  const RobotModel model = load_robot_model(test::source_dir() / "robots/icub/icub.urdf",
                                            ModelSearchPath{}, lo);
  const Kinematics kin(model);
  Eigen::VectorXd q = kin.clamp_to_limits(kin.configuration(
      {{"l_shoulder_pitch", -0.5236}, {"l_shoulder_roll", 0.5236}, {"l_elbow", 0.7854}}));
  std::vector<int> dofs;
  for (const char* n : {"l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow",
                        "l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw"})
    dofs.push_back(kin.dof_index(n));
  const Eigen::VectorXd vmax = joint_speed_limits(model, kin);
  EXPECT_NEAR(vmax[kin.dof_index("l_elbow")], 3.0, 1e-9);
  // A point on the forearm's top at home (-z of getH(7)); the Gazebo home posture is close to
  // a singularity for radial motions of points on the other side.
  const Vec3 p_FP(0.0, -0.07, -0.03);
  const Vec3 v(0.0, 0.0, 0.1);
  // Integrate 0.5 s at 1 kHz: the point follows v within 5 % (DLS damping, lambda = 1 cm).
  const Vec3 p0 = kin.frame_pose(q, "l_forearm_dh_frame") * p_FP;
  PointVelocityOptions o;
  o.time_step_s = 0.001;
  for (int k = 0; k < 500; ++k) {
    const auto c = point_velocity_command(kin, q, dofs, "l_forearm_dh_frame", p_FP, v, vmax, o);
    ASSERT_EQ(c.speed_scale, 1.0);
    q += c.qdot * 0.001;
  }
  const Vec3 p1 = kin.frame_pose(q, "l_forearm_dh_frame") * p_FP;
  EXPECT_LT(((p1 - p0) - 0.5 * v).norm(), 0.05 * 0.05);
  // A joint-speed limit scales the whole command (same direction, lower speed).
  Eigen::VectorXd slow = vmax;
  for (int d : dofs) slow[d] = 0.05;
  const auto fast = point_velocity_command(kin, q, dofs, "l_forearm_dh_frame", p_FP, v, vmax, o);
  const auto c = point_velocity_command(kin, q, dofs, "l_forearm_dh_frame", p_FP, v, slow, o);
  EXPECT_LT(c.speed_scale, 1.0);
  EXPECT_GT(c.v_RP.normalized().dot(fast.v_RP.normalized()), 1 - 1e-9);
  EXPECT_NEAR(c.v_RP.norm(), c.speed_scale * fast.v_RP.norm(), 1e-9);
  for (int d : dofs) EXPECT_LE(std::abs(c.qdot[d]), 0.05 + 1e-12);
  // A dof at its upper limit that the solution drives up is frozen.
  Eigen::VectorXd q_lim = q;
  const int elbow = kin.dof_index("l_elbow");
  const auto free_cmd = point_velocity_command(kin, q, dofs, "l_forearm_dh_frame", p_FP, v, vmax, o);
  q_lim[elbow] = free_cmd.qdot[elbow] > 0 ? kin.dof_upper()[elbow] : kin.dof_lower()[elbow];
  const auto lim = point_velocity_command(kin, q_lim, dofs, "l_forearm_dh_frame", p_FP, v, vmax, o);
  EXPECT_EQ(lim.qdot[elbow], 0.0);
  EXPECT_GE(lim.frozen_dofs, 1);
  EXPECT_THROW(point_velocity_command(kin, q, dofs, "nope", p_FP, v, vmax, o), core::InputError);
}

}  // namespace
}  // namespace periskin::robot
