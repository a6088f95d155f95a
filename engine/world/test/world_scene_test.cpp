// WorldScene: objects as primitives with their colours, robot visuals at their links,
// objects added and removed between updates, hidden bodies.
#include "engine/world/world_scene.h"

#include <gtest/gtest.h>

#include "engine/robot/sim_robot.h"
#include "tests/support/test_paths.h"

namespace periskin::world {
namespace {

ObjectSpec ball(const std::string& name, const Vec3& p) {
  ObjectSpec o;
  o.name = name;
  o.shape.radius = 0.03;
  o.motion = Motion::kStatic;
  o.X_WB = make_pose(p);
  o.rgba = Eigen::Vector4d(1, 0, 0, 1);
  return o;
}

TEST(WorldScene, ObjectsFollowTheWorld) {
  PhysicsWorld w(PhysicsSpec{});
  w.add_object(ball("a", Vec3(1, 2, 3)));
  WorldScene scene;
  scene.update(w);
  ASSERT_EQ(scene.scene().items.size(), 1u);
  const render::SceneItem& item = scene.scene().items[0];
  EXPECT_EQ(item.name, "a");
  EXPECT_TRUE(item.X_WG.translation().isApprox(Vec3(1, 2, 3)));
  EXPECT_EQ(item.rgba, Eigen::Vector4f(1, 0, 0, 1));
  const BodyId b = w.add_object(ball("b", Vec3(0, 0, 1)));
  scene.update(w);
  EXPECT_EQ(scene.scene().items.size(), 2u);
  EXPECT_EQ(scene.scene().items[0].mesh, scene.scene().items[1].mesh) << "same sphere mesh shared";
  w.remove_body(b);
  scene.update(w);
  EXPECT_EQ(scene.scene().items.size(), 1u);
}

TEST(WorldScene, RobotVisualsAtTheirLinksAndHiddenBodies) {
  PhysicsWorld w(PhysicsSpec{});
  RobotSpec r;
  r.name = "icub";
  r.urdf = test::source_dir() / "robots/icub/icub.urdf";
  r.initial_joints = {{"l_elbow", 0.8}};
  w.add_robot(r);
  WorldSceneOptions o;
  o.hidden = {"icub/head"};
  WorldScene scene(o);
  scene.update(w);
  EXPECT_GT(scene.scene().items.size(), 25u);
  EXPECT_TRUE(scene.items_of("icub/head").empty());
  const auto hand = scene.items_of("icub/l_hand");
  ASSERT_FALSE(hand.empty());
  // Items of the hand sit at the hand's pose composed with their URDF <origin>.
  const Pose X_WL = w.frame_pose("icub", "l_hand");
  const robot::Link& link = w.robot("icub").model().links[w.robot("icub").model().find_link("l_hand")];
  ASSERT_EQ(hand.size(), link.visuals.size());
  for (size_t k = 0; k < hand.size(); ++k) {
    EXPECT_TRUE(scene.scene().items[hand[k]].X_WG.isApprox(X_WL * link.visuals[k].X_LG, 1e-12));
    ASSERT_TRUE(link.visuals[k].rgba.has_value());
    EXPECT_TRUE(scene.scene().items[hand[k]].rgba.isApprox(link.visuals[k].rgba->cast<float>()));
  }
}

}  // namespace
}  // namespace periskin::world
