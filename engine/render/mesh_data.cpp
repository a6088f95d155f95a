#include "engine/render/mesh_data.h"

#include <Eigen/Geometry>

namespace periskin::render {

MeshData MeshData::faceted(const std::vector<Eigen::Vector3f>& vertices,
                           const std::vector<std::array<std::uint32_t, 3>>& triangles,
                           const std::vector<Eigen::Vector4f>& vertex_rgba) {
  MeshData m;
  m.positions = vertices;
  if (vertex_rgba.size() == vertices.size()) m.rgba = vertex_rgba;
  m.indices.reserve(triangles.size() * 3);
  for (const auto& t : triangles) {
    if (t[0] >= vertices.size() || t[1] >= vertices.size() || t[2] >= vertices.size()) continue;
    const Eigen::Vector3f n =
        (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
    if (!(n.squaredNorm() > 0.0f)) continue;
    m.indices.insert(m.indices.end(), {t[0], t[1], t[2]});
  }
  return m;
}

}  // namespace periskin::render
