// Self-collision filtering of SimRobot: off by default, by joint distance, by named pairs.
#ifndef BT_USE_DOUBLE_PRECISION
#define BT_USE_DOUBLE_PRECISION 1  // Bullet is the double-precision build
#endif
#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <gtest/gtest.h>

#include <set>

#include "engine/robot/multibody_world.h"
#include "engine/robot/sim_robot.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

// Link-name pairs in contact after collision detection.
std::set<std::pair<std::string, std::string>> touching(MultibodyWorld& w) {
  btMultiBodyDynamicsWorld& world = w.world();
  world.performDiscreteCollisionDetection();
  std::set<std::pair<std::string, std::string>> pairs;
  btDispatcher* d = world.getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    if (m->getNumContacts() == 0) continue;
    const auto a = SimRobot::find_link(m->getBody0());
    const auto b = SimRobot::find_link(m->getBody1());
    if (!a || !b) continue;
    pairs.insert(std::minmax(*a->link_name, *b->link_name));
  }
  return pairs;
}

RobotModel model() {
  return load_robot_model(test::source_dir() / "engine/robot/test/fixtures/self_collision.urdf");
}

TEST(SelfCollision, OffByDefault) {
  MultibodyWorld w;
  SimRobot r(model(), w.world());
  EXPECT_TRUE(touching(w).empty());
}

TEST(SelfCollision, OnBeyondTheJointDistance) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.self_collision = true;
  o.self_collision_min_joint_distance = 1;
  SimRobot r(model(), w.world(), o);
  const auto pairs = touching(w);
  EXPECT_EQ(pairs.size(), 1u);
  EXPECT_TRUE(pairs.count({"base", "link2"}));
}

TEST(SelfCollision, ExcludedWithinTheJointDistance) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.self_collision = true;
  o.self_collision_min_joint_distance = 2;
  SimRobot r(model(), w.world(), o);
  EXPECT_TRUE(touching(w).empty());
}

TEST(SelfCollision, ExcludedByName) {
  MultibodyWorld w;
  SimRobotOptions o;
  o.self_collision = true;
  o.disabled_collision_pairs = {{"link2", "base"}};
  SimRobot r(model(), w.world(), o);
  EXPECT_TRUE(touching(w).empty());
}

}  // namespace
}  // namespace periskin::robot
