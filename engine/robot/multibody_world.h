// MultibodyWorld: a self-contained Bullet btMultiBodyDynamicsWorld (broadphase, dispatcher,
// multibody solver) for robot tests and benchmarks. The engine's physics wrapper owns the
// real world; this one exists so that engine/robot can be exercised on its own.
#pragma once

#include <memory>

#include "engine/core/frames.h"

class btMultiBodyDynamicsWorld;

namespace periskin::robot {

class MultibodyWorld {
 public:
  explicit MultibodyWorld(const Vec3& gravity = Vec3(0, 0, -9.81));
  ~MultibodyWorld();
  MultibodyWorld(const MultibodyWorld&) = delete;
  MultibodyWorld& operator=(const MultibodyWorld&) = delete;

  btMultiBodyDynamicsWorld& world();
  /// One physics step of dt seconds.
  void step(double dt);
  /// Adds a static ground plane z = 0 (for floating robots).
  void add_ground_plane();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace periskin::robot
