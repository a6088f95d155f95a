// robots/icub against the iKin DH chains, the official iCub model and its generator.
//
// The iKin chains are implemented here independently of the model and its generator, from
// the published tables (robotology/icub-main src/libraries/iKin/src/iKinFwd.cpp: iCubArm
// "left_v2"/"right_v2", iCubEye "left_v2"/"right_v2"; tabulated in
// ../shared/reference/icub-kinematics.md). Standard DH:
//   A_i(q) = RotZ(q_i + offset_i) TransZ(d_i) TransX(a_i) RotX(alpha_i),
//   X_R_Hi(q) = H0 A_0 ... A_i, with H0 the root_link -> DH base transform of iCub < 3.0.
// URDF joints take the same angle values and signs as the iKin links.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

struct DhRow {
  std::string joint;  // URDF joint whose angle drives this link
  double a, d, alpha, offset;
};

// Torso links 0..1 (shared by all chains).
std::vector<DhRow> torso_rows() {
  return {{"torso_pitch", 0.032, 0.0, kPi / 2, 0.0},
          {"torso_roll", 0.0, -0.0055, kPi / 2, -kPi / 2}};
}

// iCubArm v2 (10 links): torso, shoulder pitch/roll/yaw, elbow, wrist prosup/pitch/yaw.
std::vector<DhRow> arm_rows(char side) {
  std::vector<DhRow> rows = torso_rows();
  if (side == 'l') {
    rows.insert(rows.end(), {{"torso_yaw", 0.0233647, -0.1433, -kPi / 2, 105.0 * kDeg},
                             {"l_shoulder_pitch", 0.0, 0.10774, -kPi / 2, kPi / 2},
                             {"l_shoulder_roll", 0.0, 0.0, kPi / 2, -kPi / 2},
                             {"l_shoulder_yaw", 0.015, 0.15228, -kPi / 2, 75.0 * kDeg},
                             {"l_elbow", -0.015, 0.0, kPi / 2, 0.0},
                             {"l_wrist_prosup", 0.0, 0.1413, kPi / 2, -kPi / 2},
                             {"l_wrist_pitch", 0.0, 0.0, kPi / 2, kPi / 2},
                             {"l_wrist_yaw", 0.0625, -0.02598, 0.0, 0.0}});
  } else {
    rows.insert(rows.end(), {{"torso_yaw", -0.0233647, -0.1433, kPi / 2, -105.0 * kDeg},
                             {"r_shoulder_pitch", 0.0, -0.10774, kPi / 2, -kPi / 2},
                             {"r_shoulder_roll", 0.0, 0.0, -kPi / 2, -kPi / 2},
                             {"r_shoulder_yaw", -0.015, -0.15228, -kPi / 2, -105.0 * kDeg},
                             {"r_elbow", 0.015, 0.0, kPi / 2, 0.0},
                             {"r_wrist_prosup", 0.0, -0.1413, kPi / 2, -kPi / 2},
                             {"r_wrist_pitch", 0.0, 0.0, kPi / 2, kPi / 2},
                             {"r_wrist_yaw", 0.0625, 0.02598, 0.0, kPi}});
  }
  return rows;
}

// iCubEye v2 (8 links): torso, neck pitch/roll/yaw, eyes tilt, eye pan.
std::vector<DhRow> eye_rows(char side) {
  std::vector<DhRow> rows = torso_rows();
  const double tilt_d = side == 'r' ? 0.034 : -0.034;
  rows.insert(rows.end(), {{"torso_yaw", 0.0, -0.2233, -kPi / 2, -kPi / 2},
                           {"neck_pitch", 0.0095, 0.0, kPi / 2, kPi / 2},
                           {"neck_roll", 0.0, 0.0, -kPi / 2, -kPi / 2},
                           {"neck_yaw", -0.0509, 0.08205, -kPi / 2, kPi / 2},
                           {"eyes_tilt", 0.0, tilt_d, -kPi / 2, 0.0},
                           {std::string(1, side) + "_eye_pan_joint", 0.0, 0.0, kPi / 2, -kPi / 2}});
  return rows;
}

Pose dh_link(const DhRow& row, double q) {
  const double th = q + row.offset;
  const double ct = std::cos(th), st = std::sin(th);
  const double ca = std::cos(row.alpha), sa = std::sin(row.alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, row.a * ct,  //
      st, ct * ca, -ct * sa, row.a * st,   //
      0, sa, ca, row.d,                    //
      0, 0, 0, 1;
  Pose X;
  X.matrix() = m;
  return X;
}

Pose h0() {
  Eigen::Matrix4d m;
  m << 0, -1, 0, 0,  //
      0, 0, -1, 0,   //
      1, 0, 0, 0,    //
      0, 0, 0, 1;
  Pose X;
  X.matrix() = m;
  return X;
}

/// X_R_Hn: iKin getH(n) with the joint angles taken from q by joint name.
Pose dh_frame(const std::vector<DhRow>& rows, int n, const Kinematics& kin,
              const Eigen::VectorXd& q) {
  Pose X = h0();
  for (int i = 0; i <= n; ++i) X = X * dh_link(rows[i], q[kin.dof_index(rows[i].joint)]);
  return X;
}

double angle_deg(const Mat3& A, const Mat3& B) {
  const double c = std::clamp(((A.transpose() * B).trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) / kDeg;
}

std::filesystem::path icub_urdf() { return test::source_dir() / "robots/icub/icub.urdf"; }

class IcubModel : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    model_ = new RobotModel(load_robot_model(icub_urdf(), ModelSearchPath{}));
    kin_ = new Kinematics(*model_);
  }
  static void TearDownTestSuite() {
    delete kin_;
    delete model_;
    kin_ = nullptr;
    model_ = nullptr;
  }
  static RobotModel* model_;
  static Kinematics* kin_;
};
RobotModel* IcubModel::model_ = nullptr;
Kinematics* IcubModel::kin_ = nullptr;
// Suite names in lower case so that `ctest -R icub` selects these tests.
using icub_model = IcubModel;

Eigen::VectorXd random_configuration(const Kinematics& kin, std::mt19937& rng) {
  Eigen::VectorXd q(kin.num_dofs());
  for (int i = 0; i < kin.num_dofs(); ++i) {
    std::uniform_real_distribution<double> u(kin.dof_lower()[i], kin.dof_upper()[i]);
    q[i] = u(rng);
  }
  return q;
}

// The joint set: official names, 23 dofs.
TEST_F(icub_model, HasTheOfficialJointNames) {
  const std::set<std::string> expected = {
      "torso_pitch", "torso_roll", "torso_yaw",
      "l_shoulder_pitch", "l_shoulder_roll", "l_shoulder_yaw", "l_elbow",
      "l_wrist_prosup", "l_wrist_pitch", "l_wrist_yaw",
      "r_shoulder_pitch", "r_shoulder_roll", "r_shoulder_yaw", "r_elbow",
      "r_wrist_prosup", "r_wrist_pitch", "r_wrist_yaw",
      "neck_pitch", "neck_roll", "neck_yaw", "eyes_tilt", "l_eye_pan_joint", "r_eye_pan_joint"};
  const std::set<std::string> got(kin_->dof_names().begin(), kin_->dof_names().end());
  EXPECT_EQ(got, expected);
  EXPECT_EQ(kin_->num_dofs(), 23);
  // Fixed base: a massless `world` link fixed to root_link (Gazebo/ROS convention).
  EXPECT_TRUE(model_->fixed_to_world);
  EXPECT_EQ(model_->root_link, "root_link");
  for (const char* f : {"root_link", "chest", "l_upper_arm", "r_upper_arm", "l_forearm",
                        "r_forearm", "l_forearm_dh_frame", "r_forearm_dh_frame", "l_hand",
                        "r_hand", "l_hand_dh_frame", "r_hand_dh_frame", "l_hand_index_tip",
                        "r_hand_index_tip", "head", "l_eye", "r_eye"})
    EXPECT_TRUE(kin_->has_frame(f)) << f;
}

// Limits: the robot's (icub-models) limits, in degrees.
TEST_F(icub_model, JointLimitsAreTheRobotLimits) {
  const std::map<std::string, std::pair<double, double>> limits_deg = {
      {"torso_pitch", {-20, 70}},      {"torso_roll", {-30, 30}},
      {"torso_yaw", {-50, 50}},        {"shoulder_pitch", {-95.5, 10}},
      {"shoulder_roll", {0, 160.8}},   {"shoulder_yaw", {-37, 80}},
      {"elbow", {15, 106}},            {"wrist_prosup", {-60, 60}},
      {"wrist_pitch", {-80, 25}},      {"wrist_yaw", {-20, 25}},
      {"neck_pitch", {-40, 22}},       {"neck_roll", {-20, 20}},
      {"neck_yaw", {-50, 50}},         {"eyes_tilt", {-30, 30}},
      {"l_eye_pan_joint", {-30, 55}},  {"r_eye_pan_joint", {-55, 30}}};
  for (int i = 0; i < kin_->num_dofs(); ++i) {
    std::string name = kin_->dof_names()[i];
    if (!limits_deg.count(name)) name = name.substr(2);  // l_/r_ arm joints
    ASSERT_TRUE(limits_deg.count(name)) << kin_->dof_names()[i];
    EXPECT_NEAR(kin_->dof_lower()[i], limits_deg.at(name).first * kDeg, 1e-8) << name;
    EXPECT_NEAR(kin_->dof_upper()[i], limits_deg.at(name).second * kDeg, 1e-8) << name;
  }
}

// Acceptance: FK of both arms and both eyes equals the iKin DH chains within 1 mm and
// 0.5 deg at 50 random configurations within the limits.
TEST_F(icub_model, ForwardKinematicsMatchesIkinDhChains) {
  struct Target {
    std::string frame;
    std::vector<DhRow> rows;
    int n;  // getH(n)
  };
  const std::vector<Target> targets = {
      {"l_forearm_dh_frame", arm_rows('l'), 7}, {"l_hand_dh_frame", arm_rows('l'), 9},
      {"r_forearm_dh_frame", arm_rows('r'), 7}, {"r_hand_dh_frame", arm_rows('r'), 9},
      {"l_eye", eye_rows('l'), 7},              {"r_eye", eye_rows('r'), 7}};
  std::mt19937 rng(20161116);
  std::map<std::string, std::pair<double, double>> worst;  // m, deg
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = random_configuration(*kin_, rng);
    for (const Target& t : targets) {
      const Pose X_RH = dh_frame(t.rows, t.n, *kin_, q);
      const Pose X_RF = kin_->frame_pose(q, t.frame);
      const double dp = (X_RH.translation() - X_RF.translation()).norm();
      const double da = angle_deg(X_RH.linear(), X_RF.linear());
      EXPECT_LT(dp, 1e-3) << t.frame << " trial " << trial;
      EXPECT_LT(da, 0.5) << t.frame << " trial " << trial;
      auto& w = worst[t.frame];
      w.first = std::max(w.first, dp);
      w.second = std::max(w.second, da);
    }
  }
  for (const auto& [frame, w] : worst) {
    std::printf("  %-20s max |dp| %.3g m, max angle %.3g deg\n", frame.c_str(), w.first, w.second);
    RecordProperty(frame + "_max_dp_m", std::to_string(w.first));
  }
}

// Eye frames are camera optical frames: at q = 0 +z looks forward (-x of root_link), +x to the
// robot's right (+y), +y down (-z); baseline 0.068 m.
TEST_F(icub_model, EyesAreOpticalFrames) {
  const Eigen::VectorXd q = kin_->zero_configuration();
  const Pose L = kin_->frame_pose(q, "l_eye"), R = kin_->frame_pose(q, "r_eye");
  for (const Pose* X : {&L, &R}) {
    EXPECT_TRUE(X->linear().col(2).isApprox(-Vec3::UnitX(), 1e-9));
    EXPECT_TRUE(X->linear().col(0).isApprox(Vec3::UnitY(), 1e-9));
    EXPECT_TRUE(X->linear().col(1).isApprox(-Vec3::UnitZ(), 1e-9));
  }
  EXPECT_NEAR((L.translation() - R.translation()).norm(), 0.068, 1e-9);
  EXPECT_LT(L.translation().y(), 0.0);  // left eye at -y
}

// Every moving body has mass; the upper body weighs like an iCub's.
TEST_F(icub_model, MassesArePlausible) {
  double total = 0;
  for (const Link& link : model_->links) {
    total += link.inertial.mass;
    if (link.parent_joint >= 0) {
      EXPECT_GT(link.inertial.mass, 0.0) << link.name;
      const Eigen::SelfAdjointEigenSolver<Mat3> eig(link.inertial.I_Cm_L);
      EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << link.name;
    }
  }
  EXPECT_GT(total, 10.0);
  EXPECT_LT(total, 16.0);
  const int fa = model_->find_link("l_forearm");
  ASSERT_GE(fa, 0);
  EXPECT_NEAR(model_->links[fa].inertial.mass, 0.64, 1e-9);
}

// The forearm is a cylinder about 0.14 m long with a 0.03-0.04 m radius.
TEST_F(icub_model, ForearmIsSizedLikeTheRobot) {
  const int fa = model_->find_link("l_forearm");
  ASSERT_GE(fa, 0);
  bool found = false;
  for (const GeometryElement& g : model_->links[fa].collisions) {
    if (g.geometry.type != GeometryType::kCylinder) continue;
    found = true;
    EXPECT_GE(g.geometry.radius, 0.03);
    EXPECT_LE(g.geometry.radius, 0.04);
    EXPECT_NEAR(g.geometry.length, 0.14, 0.01);
  }
  EXPECT_TRUE(found);
}

// The official model's dh frames at q = 0 agree within 1.5 cm (CAD vs DH); with the same
// joint values their rotations agree (same joint names, axes and signs).
TEST_F(icub_model, AgreesWithTheOfficialModel) {
  PERISKIN_REQUIRE_SHARED();
  const auto official_urdf =
      test::shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf";
  LoadOptions options;
  options.load_visual_meshes = false;
  options.load_collision_meshes = false;
  const RobotModel official =
      load_robot_model(official_urdf, ModelSearchPath{{test::shared_dir() / "reference"}}, options);
  const Kinematics okin(official);

  const std::vector<std::string> frames = {"l_forearm_dh_frame", "r_forearm_dh_frame",
                                           "l_hand_dh_frame",    "r_hand_dh_frame",
                                           "l_eye",              "r_eye",
                                           "chest",              "l_upper_arm",
                                           "r_upper_arm"};
  for (const std::string& f : frames) {
    const Pose A = kin_->frame_pose(kin_->zero_configuration(), f);
    const Pose B = okin.frame_pose(okin.zero_configuration(), f);
    const double dp = (A.translation() - B.translation()).norm();
    std::printf("  q = 0: %-20s %.2f mm, %.4f deg from the official model\n", f.c_str(), 1e3 * dp,
                angle_deg(A.linear(), B.linear()));
    EXPECT_LT(dp, 0.015) << f;
    EXPECT_LT(angle_deg(A.linear(), B.linear()), 0.01) << f;
  }

  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_configuration(*kin_, rng);
    Eigen::VectorXd oq = okin.zero_configuration();
    for (int i = 0; i < kin_->num_dofs(); ++i) oq[okin.dof_index(kin_->dof_names()[i])] = q[i];
    for (const std::string& f : frames) {
      const Pose A = kin_->frame_pose(q, f);
      const Pose B = okin.frame_pose(oq, f);
      EXPECT_LT(angle_deg(A.linear(), B.linear()), 0.01) << f << " trial " << trial;
      EXPECT_LT((A.translation() - B.translation()).norm(), 0.015) << f << " trial " << trial;
    }
  }
}

// The committed URDF is what tools/robots/generate_icub_urdf.py writes, byte for byte.
TEST(icub_generator, CommittedUrdfIsUpToDate) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 not found: cannot rerun tools/robots/generate_icub_urdf.py";
  const auto out = std::filesystem::path(::testing::TempDir()) / "icub_fk_test_generated.urdf";
  const std::string cmd = "python3 '" +
                          (test::source_dir() / "tools/robots/generate_icub_urdf.py").string() +
                          "' --stdout > '" + out.string() + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  const std::string generated = slurp(out), committed = slurp(icub_urdf());
  std::filesystem::remove(out);
  ASSERT_FALSE(generated.empty());
  EXPECT_TRUE(generated == committed)
      << "robots/icub/icub.urdf is out of date: run python3 tools/robots/generate_icub_urdf.py";
}

// robots/icub/cameras.yaml: both eye cameras on frames of the model, iCub default intrinsics.
TEST_F(icub_model, CamerasFileDescribesTheEyes) {
  const YAML::Node root = YAML::LoadFile((test::source_dir() / "robots/icub/cameras.yaml").string());
  ASSERT_TRUE(root["cameras"]);
  int n = 0;
  for (const auto& entry : root["cameras"]) {
    const std::string name = entry.first.as<std::string>();
    const YAML::Node c = entry.second;
    ++n;
    EXPECT_TRUE(kin_->has_frame(c["frame"].as<std::string>())) << name;
    EXPECT_EQ(c["width"].as<int>(), 320);
    EXPECT_EQ(c["height"].as<int>(), 240);
    EXPECT_DOUBLE_EQ(c["fx"].as<double>(), 257.34);
    EXPECT_DOUBLE_EQ(c["fy"].as<double>(), 257.34);
    EXPECT_DOUBLE_EQ(c["cx"].as<double>(), 160.0);
    EXPECT_DOUBLE_EQ(c["cy"].as<double>(), 120.0);
  }
  EXPECT_EQ(n, 2);
  EXPECT_EQ(root["cameras"]["left"]["frame"].as<std::string>(), "l_eye");
  EXPECT_EQ(root["cameras"]["right"]["frame"].as<std::string>(), "r_eye");
}

}  // namespace
}  // namespace periskin::robot
