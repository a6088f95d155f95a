// Physics world: free fall, resting contact, kinematic motion, contacts, ray casts.
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "engine/world/physics_world.h"

namespace periskin::world {
namespace {

ObjectSpec sphere(const std::string& name, const Vec3& p, double r = 0.05, double mass = 1.0) {
  ObjectSpec o;
  o.name = name;
  o.shape.type = ShapeType::kSphere;
  o.shape.radius = r;
  o.mass = mass;
  o.X_WB = make_pose(p);
  return o;
}

ObjectSpec static_box(const std::string& name, const Vec3& p, const Vec3& size) {
  ObjectSpec o;
  o.name = name;
  o.shape.type = ShapeType::kBox;
  o.shape.size = size;
  o.motion = Motion::kStatic;
  o.X_WB = make_pose(p);
  return o;
}

TEST(PhysicsWorld, FreeFallFollowsTheParabolaWithinOneMillimetre) {
  PhysicsWorld w{PhysicsSpec{}};  // default physics: 1 ms step, 2 substeps
  const double z0 = 2.0, g = 9.81;
  const BodyId id = w.add_object(sphere("ball", Vec3(0, 0, z0)));
  double worst = 0.0;
  while (w.time() < 0.3 - 1e-12) {
    w.step();
    const double t = w.time();
    const double z = w.pose(id).translation().z();
    worst = std::max(worst, std::abs(z - (z0 - 0.5 * g * t * t)));
  }
  EXPECT_NEAR(w.time(), 0.3, 1e-12);
  EXPECT_LT(worst, 1e-3);
  // ... and not by accident: it really fell by g t^2 / 2 = 0.441 m.
  EXPECT_NEAR(w.pose(id).translation().z(), z0 - 0.5 * g * 0.09, 1e-3);
  EXPECT_NEAR(w.linear_velocity(id).z(), -g * 0.3, 0.01);
}

TEST(PhysicsWorld, SphereComesToRestOnAStaticBox) {
  PhysicsWorld w{PhysicsSpec{}};
  w.add_object(static_box("table", Vec3(0, 0, 0.5), Vec3(1, 1, 0.1)));  // top at z = 0.55
  const BodyId ball = w.add_object(sphere("ball", Vec3(0.1, 0, 1.0), 0.05, 0.2));
  for (int i = 0; i < 2000; ++i) w.step();
  EXPECT_NEAR(w.pose(ball).translation().z(), 0.55 + 0.05, 2e-3);
  EXPECT_LT(w.linear_velocity(ball).norm(), 1e-3);
  EXPECT_NEAR(w.pose(ball).translation().x(), 0.1, 1e-3);
  // The resting contact is reported between the two, with an upward normal on the ball.
  ASSERT_FALSE(w.contacts().empty());
  const ContactPoint& c = w.contacts().front();
  const BodyId table = *w.find("table");
  EXPECT_TRUE((c.a == ball && c.b == table) || (c.a == table && c.b == ball));
  EXPECT_NEAR(c.p_W.z(), 0.55, 2e-3);
  EXPECT_NEAR(std::abs(c.n_W.z()), 1.0, 1e-6);
}

TEST(PhysicsWorld, KinematicBodyMovesAlongItsCommandedTwist) {
  PhysicsWorld w{PhysicsSpec{}};
  ObjectSpec o = sphere("probe", Vec3(0, 0, 1));
  o.motion = Motion::kKinematic;
  o.mass = 0.0;
  const BodyId id = w.add_object(o);
  w.set_velocity(id, Vec3(0.1, 0, 0), Vec3::Zero());
  for (int i = 0; i < 500; ++i) w.step();
  EXPECT_NEAR(w.pose(id).translation().x(), 0.05, 1e-9);
  EXPECT_NEAR(w.pose(id).translation().z(), 1.0, 1e-12);  // no gravity on kinematic bodies
  EXPECT_NEAR(w.linear_velocity(id).x(), 0.1, 1e-6);
  w.set_pose(id, make_pose(Vec3(1, 2, 3)));
  w.set_velocity(id, Vec3::Zero(), Vec3::Zero());
  w.step();
  EXPECT_TRUE(w.pose(id).translation().isApprox(Vec3(1, 2, 3), 1e-12));
}

TEST(PhysicsWorld, KinematicBodyPushesADynamicOne) {
  PhysicsWorld w{PhysicsSpec{}};
  w.add_object(static_box("floor", Vec3(0, 0, -0.05), Vec3(10, 10, 0.1)));
  ObjectSpec pusher = static_box("pusher", Vec3(-0.3, 0, 0.05), Vec3(0.1, 0.5, 0.1));
  pusher.motion = Motion::kKinematic;
  const BodyId p = w.add_object(pusher);
  const BodyId ball = w.add_object(sphere("ball", Vec3(0, 0, 0.05), 0.05, 0.1));
  w.set_velocity(p, Vec3(0.2, 0, 0), Vec3::Zero());
  for (int i = 0; i < 2000; ++i) w.step();
  EXPECT_GT(w.pose(ball).translation().x(), 0.05);  // pushed ahead of the pusher
  EXPECT_GT(w.pose(ball).translation().x(), w.pose(p).translation().x());
}

TEST(PhysicsWorld, RayCastFindsTheNearestSurface) {
  PhysicsWorld w{PhysicsSpec{}};
  w.add_object(static_box("wall", Vec3(1, 0, 0), Vec3(0.2, 1, 1)));
  const RayHit hit = w.ray_cast(Vec3(0, 0, 0), Vec3(2, 0, 0));
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(w.info(hit.body).name, "wall");
  EXPECT_NEAR(hit.distance, 0.9, 1e-3);
  EXPECT_NEAR(hit.n_W.x(), -1.0, 1e-6);
  EXPECT_FALSE(w.ray_cast(Vec3(0, 0, 0), Vec3(0, 2, 0)).hit);
}

TEST(PhysicsWorld, ForcesActOverTheWholeStep) {
  PhysicsSpec spec;
  spec.gravity = Vec3::Zero();
  PhysicsWorld w{spec};
  const BodyId id = w.add_object(sphere("ball", Vec3::Zero(), 0.05, 2.0));
  for (int i = 0; i < 100; ++i) {
    w.apply_force(id, Vec3(4.0, 0, 0), w.pose(id).translation());
    w.step();
  }
  EXPECT_NEAR(w.linear_velocity(id).x(), 4.0 / 2.0 * 0.1, 1e-9);  // a t
}

TEST(PhysicsWorld, NamesAreUniqueAndBodiesRemovable) {
  PhysicsWorld w{PhysicsSpec{}};
  const BodyId a = w.add_object(sphere("a", Vec3::Zero()));
  EXPECT_THROW(w.add_object(sphere("a", Vec3::Zero())), core::InputError);
  w.remove_body(a);
  EXPECT_FALSE(w.exists(a));
  EXPECT_FALSE(w.find("a").has_value());
  EXPECT_THROW(w.pose(a), core::Error);
}

}  // namespace
}  // namespace periskin::world
