// Bullet collision shapes of one link (engine-internal: exposes Bullet types). Primitives
// become Bullet primitives; meshes become convex hulls (the mesh's distinct vertices when
// there are few, else a btShapeHull simplification), all with a small margin set before
// their bounding boxes are computed.
#pragma once

#include <memory>
#include <vector>

#include "engine/core/frames.h"
#include "engine/robot/robot_model.h"

class btCollisionShape;
class btCompoundShape;

namespace periskin::robot {

struct LinkShapeOptions {
  double margin = 0.001;      // m
  int max_hull_vertices = 128;
};

/// The link's collision elements as one compound shape in frame B (X_BL: the link frame in
/// B). Returns nullptr when the link has no collision geometry. `owned` receives the child
/// shapes, which must outlive the compound.
std::unique_ptr<btCompoundShape> build_link_shape(
    const Link& link, const Pose& X_BL, const LinkShapeOptions& options,
    std::vector<std::unique_ptr<btCollisionShape>>& owned);

}  // namespace periskin::robot
