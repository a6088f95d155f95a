#include "engine/skin/stimulus.h"

#include <algorithm>

#include "engine/skin/shape_queries.h"

namespace periskin::skin {

void collect_stimuli(const world::PhysicsWorld& world, const std::vector<world::BodyId>& exclude,
                     std::vector<Stimulus>& out) {
  out.clear();
  for (const world::BodyId id : world.body_ids()) {
    const auto& info = world.info(id);
    if (!info.stimulus || !has_volume(info.shape)) continue;
    if (std::find(exclude.begin(), exclude.end(), id) != exclude.end()) continue;
    Stimulus s;
    s.body = id;
    s.name = info.name;
    s.shape = info.shape;
    // The shape may sit off the body origin (robot stimulus frames): X_WS = X_WB X_BS and
    // v_WS = v_WB + w_WB x (R_WB p_BS).
    const Pose X_WB = world.pose(id);
    s.X_WS = X_WB * info.X_BS;
    s.w_WS = world.angular_velocity(id);
    s.v_WS = world.linear_velocity(id) + s.w_WS.cross(X_WB.linear() * info.X_BS.translation());
    s.bounding_radius = bounding_radius(info.shape);
    out.push_back(std::move(s));
  }
}

}  // namespace periskin::skin
