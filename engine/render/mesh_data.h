// MeshData: a triangle mesh ready for the GPU, in its own frame G (metres): positions,
// per-vertex unit normals, optional per-vertex colours, and triangle indices
// (counter-clockwise seen from outside). CPU-side only; Renderer uploads it on first use.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace periskin::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;  ///< m, in G
  std::vector<Eigen::Vector3f> normals;    ///< unit, one per position
  std::vector<Eigen::Vector4f> rgba;       ///< empty (white) or one per position, 0..1
  std::vector<std::uint32_t> indices;      ///< 3 per triangle

  std::size_t num_triangles() const { return indices.size() / 3; }
  std::size_t num_vertices() const { return positions.size(); }

  /// A flat-shaded mesh from an indexed one (every triangle gets its own three vertices and
  /// its face normal: right for CAD meshes with sharp edges). `vertex_rgba` is empty or one
  /// colour per input vertex. Degenerate triangles are dropped.
  static MeshData flat_shaded(const std::vector<Eigen::Vector3f>& vertices,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<Eigen::Vector4f>& vertex_rgba = {});
};

}  // namespace periskin::render
