// Tests of Kinematics: analytic frame poses of the fixture arm, point Jacobians against
// finite differences.
#include <gtest/gtest.h>

#include <random>

#include "engine/core/error.h"
#include "engine/robot/kinematics.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

RobotModel arm() {
  return load_robot_model(test::source_dir() / "engine/robot/test/fixtures/arm.urdf",
                          {{test::source_dir() / "engine/robot"}});
}

Mat3 Rz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 Ry(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }

TEST(Kinematics, DofsAndLimits) {
  const Kinematics k(arm());
  ASSERT_EQ(k.num_dofs(), 4);
  EXPECT_EQ(k.dof_names(), (std::vector<std::string>{"j1", "j2", "j3", "wrist"}));
  EXPECT_EQ(k.dof_index("j3"), 2);
  EXPECT_THROW(k.dof_index("tool_joint"), core::InputError);
  try {
    k.dof_index("elbow");
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("elbow"), std::string::npos);
  }
  EXPECT_DOUBLE_EQ(k.dof_lower()[1], -1.5);
  EXPECT_DOUBLE_EQ(k.dof_upper()[2], 0.1);
  EXPECT_TRUE(std::isinf(k.dof_upper()[3]));
  EXPECT_EQ(k.zero_configuration().size(), 4);
  EXPECT_TRUE(k.has_frame("tool_frame"));
  EXPECT_TRUE(k.has_frame("link2"));
  EXPECT_TRUE(k.has_frame("world"));
  EXPECT_FALSE(k.has_frame("nope"));
  EXPECT_THROW(k.frame_pose(k.zero_configuration(), "nope"), core::InputError);
  EXPECT_THROW(k.frame_pose(Eigen::VectorXd::Zero(2), "link2"), core::InputError);
}

TEST(Kinematics, FramePosesMatchHandComputation) {
  const Kinematics k(arm());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(4);
    q << 2 * u(rng), 1.5 * u(rng), 0.05 + 0.05 * u(rng), 3 * u(rng);
    // tool: base (0,0,0.1) -> Rz(q1) -> (0,0,0.3) -> Ry(q2) -> (0.2 + q3 + 0.05, 0, 0) -> Rz(pi/2).
    const Vec3 p = Vec3(0, 0, 0.1) + Rz(q[0]) * (Vec3(0, 0, 0.3) + Ry(q[1]) * Vec3(0.25 + q[2], 0, 0));
    const Mat3 R = Rz(q[0]) * Ry(q[1]) * Rz(M_PI / 2);
    const Pose X = k.frame_pose(q, "tool_frame");
    EXPECT_TRUE(X.translation().isApprox(p, 1e-12)) << X.translation().transpose();
    EXPECT_TRUE(X.linear().isApprox(R, 1e-12));
    // hand: 0.02 past link3, rotated by the wrist about x.
    const Pose H = k.frame_pose(q, "hand");
    const Vec3 ph = Vec3(0, 0, 0.1) + Rz(q[0]) * (Vec3(0, 0, 0.3) + Ry(q[1]) * Vec3(0.22 + q[2], 0, 0));
    EXPECT_TRUE(H.translation().isApprox(ph, 1e-12));
    EXPECT_TRUE(H.linear().isApprox(Rz(q[0]) * Ry(q[1]) * Eigen::AngleAxisd(q[3], Vec3::UnitX()).toRotationMatrix(), 1e-12));
    // Frames on the root do not move; world is 1 m below the root, turned by -0.5 rad.
    const Pose C = k.frame_pose(q, "camera_frame");
    EXPECT_TRUE(C.translation().isApprox(Vec3(0.1, 0, 0.05), 1e-12));
    EXPECT_TRUE(C.linear().isApprox(Ry(0.3), 1e-12));
    const Pose W = k.frame_pose(q, "world");
    EXPECT_TRUE((W.linear() * Vec3(0, 0, 1) + W.translation()).isApprox(Vec3::Zero(), 1e-12) ||
                (W * Vec3(0, 0, 1)).norm() < 1e-12);
    EXPECT_TRUE(W.linear().isApprox(Rz(-0.5), 1e-12));
  }
}

// Relative error of J against central differences of frame_pose.
double jacobian_error(const Kinematics& k, const Eigen::VectorXd& q, const std::string& frame,
                      const Vec3& p_FP) {
  const Eigen::MatrixXd J = k.point_jacobian(q, frame, p_FP);
  Eigen::MatrixXd J_fd(3, k.num_dofs());
  const double h = 1e-6;
  for (int i = 0; i < k.num_dofs(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    J_fd.col(i) = (k.frame_pose(qp, frame) * p_FP - k.frame_pose(qm, frame) * p_FP) / (2 * h);
  }
  return (J - J_fd).norm() / std::max(J.norm(), 1e-9);
}

TEST(Kinematics, PointJacobiansMatchFiniteDifferences) {
  const Kinematics k(arm());
  const std::vector<std::string> frames{"link1", "link2", "link3", "tool_frame", "hand"};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 0; n < 20; ++n) {
    Eigen::VectorXd q(4);
    q << 2 * u(rng), 1.5 * u(rng), 0.05 + 0.05 * u(rng), 3 * u(rng);
    const Vec3 p(0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng));
    const std::string& frame = frames[n % frames.size()];
    EXPECT_LT(jacobian_error(k, q, frame, p), 1e-6) << frame << " point " << n;
  }
  // Points on the root do not move.
  EXPECT_DOUBLE_EQ(k.point_jacobian(k.zero_configuration(), "camera_frame", Vec3(1, 2, 3)).norm(), 0);
}

TEST(Kinematics, FrameJacobianMatchesFiniteDifferences) {
  const Kinematics k(arm());
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::string frame : {"tool_frame", "hand", "link2"}) {
    Eigen::VectorXd q(4);
    q << 2 * u(rng), 1.5 * u(rng), 0.05 + 0.05 * u(rng), 3 * u(rng);
    const Eigen::MatrixXd J = k.frame_jacobian(q, frame);
    Eigen::MatrixXd J_fd(6, 4);
    const double h = 1e-6;
    for (int i = 0; i < 4; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Pose Xp = k.frame_pose(qp, frame), Xm = k.frame_pose(qm, frame);
      // dR/dq R^T is the skew matrix of w.
      const Mat3 S = (Xp.linear() - Xm.linear()) / (2 * h) * k.frame_pose(q, frame).linear().transpose();
      J_fd.block<3, 1>(0, i) = Vec3(S(2, 1), S(0, 2), S(1, 0));
      J_fd.block<3, 1>(3, i) = (Xp.translation() - Xm.translation()) / (2 * h);
    }
    EXPECT_LT((J - J_fd).norm() / J.norm(), 1e-6) << frame;
  }
}

TEST(Kinematics, ConfigurationByName) {
  const Kinematics k(arm());
  const Eigen::VectorXd q = k.configuration({{"j2", 0.3}, {"wrist", -1.0}});
  EXPECT_EQ(q, (Eigen::VectorXd(4) << 0, 0.3, 0, -1.0).finished());
  EXPECT_THROW(k.configuration({{"nope", 1.0}}), core::InputError);
  const Eigen::VectorXd c = k.clamp_to_limits((Eigen::VectorXd(4) << 5, -5, 1, 100).finished());
  EXPECT_EQ(c, (Eigen::VectorXd(4) << 2, -1.5, 0.1, 100).finished());
}

}  // namespace
}  // namespace periskin::robot
