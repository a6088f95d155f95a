#include "engine/render/mesh_data.h"

#include <Eigen/Geometry>

namespace periskin::render {

MeshData MeshData::flat_shaded(const std::vector<Eigen::Vector3f>& vertices,
                               const std::vector<std::array<std::uint32_t, 3>>& triangles,
                               const std::vector<Eigen::Vector4f>& vertex_rgba) {
  MeshData m;
  const bool coloured = !vertex_rgba.empty() && vertex_rgba.size() == vertices.size();
  m.positions.reserve(triangles.size() * 3);
  m.normals.reserve(triangles.size() * 3);
  m.indices.reserve(triangles.size() * 3);
  if (coloured) m.rgba.reserve(triangles.size() * 3);
  for (const auto& t : triangles) {
    if (t[0] >= vertices.size() || t[1] >= vertices.size() || t[2] >= vertices.size()) continue;
    const Eigen::Vector3f& a = vertices[t[0]];
    const Eigen::Vector3f& b = vertices[t[1]];
    const Eigen::Vector3f& c = vertices[t[2]];
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    if (!(len > 0.0f)) continue;
    n /= len;
    for (int k = 0; k < 3; ++k) {
      m.indices.push_back(static_cast<std::uint32_t>(m.positions.size()));
      m.positions.push_back(vertices[t[k]]);
      m.normals.push_back(n);
      if (coloured) m.rgba.push_back(vertex_rgba[t[k]]);
    }
  }
  return m;
}

}  // namespace periskin::render
