// A minimal btMultiBodyDynamicsWorld.
#include "engine/robot/multibody_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

namespace periskin::robot {

struct MultibodyWorld::Impl {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btRigidBody> ground;

  ~Impl() {
    if (ground) world.removeRigidBody(ground.get());
  }
};

MultibodyWorld::MultibodyWorld(const Vec3& gravity) : impl_(std::make_unique<Impl>()) {
  impl_->world.setGravity(btVector3(gravity.x(), gravity.y(), gravity.z()));
}

MultibodyWorld::~MultibodyWorld() = default;

btMultiBodyDynamicsWorld& MultibodyWorld::world() { return impl_->world; }

void MultibodyWorld::step(double dt) { impl_->world.stepSimulation(dt, 0, dt); }

void MultibodyWorld::add_ground_plane() {
  if (impl_->ground) return;
  impl_->ground_shape = std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0);
  btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, impl_->ground_shape.get());
  impl_->ground = std::make_unique<btRigidBody>(info);
  impl_->world.addRigidBody(impl_->ground.get());
}

}  // namespace periskin::robot
