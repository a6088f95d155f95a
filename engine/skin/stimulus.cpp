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
    s.X_WS = world.pose(id);
    s.v_WS = world.linear_velocity(id);
    s.w_WS = world.angular_velocity(id);
    s.bounding_radius = bounding_radius(info.shape);
    out.push_back(std::move(s));
  }
}

}  // namespace periskin::skin
