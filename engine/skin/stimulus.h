// Stimulus: one body the skin senses, as the proximity sensor sees it in a step.
//
// Frames: X_WS pose of the shape frame S in W (the body frame: primitives are centred at
// their body origin), v_WS velocity of the origin and w_WS angular velocity in W (m/s,
// rad/s). bounding_radius (m) bounds the shape around the origin.
// collect_stimuli gathers every body flagged `stimulus` that has a primitive shape.
#pragma once

#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/world/physics_world.h"

namespace periskin::skin {

struct Stimulus {
  world::BodyId body = -1;
  std::string name;
  world::ShapeSpec shape;
  Pose X_WS = Pose::Identity();
  Vec3 v_WS = Vec3::Zero();
  Vec3 w_WS = Vec3::Zero();
  double bounding_radius = 0.0;
};

/// Every stimulus body of the world with a primitive shape, ascending body id, leaving out
/// the bodies in `exclude` (the skin's own bodies). Reuses `out`'s storage.
void collect_stimuli(const world::PhysicsWorld& world, const std::vector<world::BodyId>& exclude,
                     std::vector<Stimulus>& out);

}  // namespace periskin::skin
