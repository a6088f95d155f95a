// The official iCub model in Bullet: 2 s at 1 ms with the legs locked and every other joint
// holding position (motors and PD torques), and position/velocity control of an arm.
#ifndef BT_USE_DOUBLE_PRECISION
#define BT_USE_DOUBLE_PRECISION 1  // Bullet is the double-precision build
#endif
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>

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

// Collision hulls hug their meshes: no 4 cm default margin (at most the 1 mm margin plus
// Bullet's AABB slack), and the simplification of large meshes loses little of their extent.
TEST(OfficialShapes, HullBoxesMatchMeshBoxes) {
  PERISKIN_REQUIRE_SHARED();
  const RobotModel& m = official_model();
  MultibodyWorld w;
  SimRobot r(m, w.world(), official_options(ControlMode::kPdTorque));
  const std::vector<Pose> X_WL = r.link_poses();
  double worst_out = 0, worst_in = 0;
  int checked = 0;
  for (std::size_t b = 0; b < m.links.size(); ++b) {
    const auto& l = m.links[b];
    if (l.collisions.size() != 1 || !l.collisions[0].mesh) continue;
    const btCollisionObject* co = r.collision_object(static_cast<int>(b));
    ASSERT_NE(co, nullptr) << l.name;
    // Both boxes in the collider's own frame B (the body's principal axes).
    btVector3 lo, hi;
    btTransform identity;
    identity.setIdentity();
    co->getCollisionShape()->getAabb(identity, lo, hi);
    const btTransform& X = co->getWorldTransform();
    const btQuaternion q = X.getRotation();
    const Pose X_WB = make_pose(Vec3(X.getOrigin().x(), X.getOrigin().y(), X.getOrigin().z()),
                                Quat(q.w(), q.x(), q.y(), q.z()).toRotationMatrix());
    const Pose X_BL = X_WB.inverse() * X_WL[b];
    Vec3 mlo = Vec3::Constant(1e9), mhi = Vec3::Constant(-1e9);
    for (const auto& v : l.collisions[0].mesh->vertices) {
      const Vec3 p = X_BL * v;
      mlo = mlo.cwiseMin(p);
      mhi = mhi.cwiseMax(p);
    }
    const Vec3 blo(lo.x(), lo.y(), lo.z()), bhi(hi.x(), hi.y(), hi.z());
    worst_out = std::max(worst_out, std::max((mlo - blo).maxCoeff(), (bhi - mhi).maxCoeff()));
    worst_in = std::max(worst_in, std::max((blo - mlo).maxCoeff(), (mhi - bhi).maxCoeff()));
    ++checked;
  }
  EXPECT_GT(checked, 50);
  EXPECT_LT(worst_out, 0.0025) << "a hull box sticks out of its mesh box by " << worst_out << " m";
  EXPECT_LT(worst_in, 0.005) << "a hull box falls short of its mesh box by " << worst_in << " m";
  std::cout << checked << " mesh hulls: box at most " << worst_out * 1000 << " mm larger and "
            << worst_in * 1000 << " mm smaller than the mesh's\n";
}

// Self-collision on, pairs up to 3 movable joints apart ignored, Gazebo home pose (shoulder
// pitch -0.52, roll 0.52, elbow 0.785): only neighbouring fingers touch (< 1 mm deep), and
// the robot holds still. At q = 0 the arms sit 13-18 mm deep in the hips instead.
TEST(OfficialSelfCollision, HomePoseHoldsWithSelfCollision) {
  PERISKIN_REQUIRE_SHARED();
  MultibodyWorld w;
  SimRobotOptions o = official_options(ControlMode::kPdTorque);
  o.self_collision = true;
  o.self_collision_min_joint_distance = 3;
  for (const std::string side : {"l_", "r_"}) {
    o.initial_positions[side + "shoulder_pitch"] = -0.52;
    o.initial_positions[side + "shoulder_roll"] = 0.52;
    o.initial_positions[side + "elbow"] = 0.785;
  }
  SimRobot r(official_model(), w.world(), o);
  btMultiBodyDynamicsWorld& world = w.world();
  world.performDiscreteCollisionDetection();
  std::set<std::pair<std::string, std::string>> pairs;
  double deepest = 0;
  for (int i = 0; i < world.getDispatcher()->getNumManifolds(); ++i) {
    const btPersistentManifold* mf = world.getDispatcher()->getManifoldByIndexInternal(i);
    if (mf->getNumContacts() == 0) continue;
    const auto a = SimRobot::find_link(mf->getBody0());
    const auto b = SimRobot::find_link(mf->getBody1());
    ASSERT_TRUE(a && b);
    pairs.insert(std::minmax(*a->link_name, *b->link_name));
    for (int c = 0; c < mf->getNumContacts(); ++c) {
      deepest = std::min(deepest, static_cast<double>(mf->getContactPoint(c).getDistance()));
    }
  }
  EXPECT_LE(pairs.size(), 8u);
  EXPECT_GT(deepest, -0.001);
  for (const auto& [a, b] : pairs) {
    EXPECT_TRUE(a.find("hand") != std::string::npos && b.find("hand") != std::string::npos) << a << " - " << b;
  }
  const std::vector<Pose> start = r.link_poses();
  for (int step = 0; step < 2000; ++step) {
    r.pre_step(0.001);
    w.step(0.001);
  }
  double worst = 0;
  const std::vector<Pose> now = r.link_poses();
  for (std::size_t b = 0; b < now.size(); ++b) {
    ASSERT_TRUE(now[b].matrix().allFinite());
    worst = std::max(worst, (now[b].translation() - start[b].translation()).norm());
  }
  EXPECT_LT(worst, 0.01);
  std::cout << pairs.size() << " self-contact pairs at the home pose (deepest " << -deepest * 1000
            << " mm); largest link displacement after 2 s " << worst * 1000 << " mm\n";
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
