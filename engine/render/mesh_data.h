// MeshData: a triangle mesh ready for the GPU, in its own frame G (metres): positions,
// per-vertex unit normals (or none: faceted), optional per-vertex colours, and triangle
// indices (counter-clockwise seen from outside). CPU-side only; Renderer uploads it on
// first use.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace periskin::render {

struct MeshData {
  std::vector<Eigen::Vector3f> positions;  ///< m, in G
  /// Unit, one per position; empty: faceted, the renderer shades every triangle with its
  /// own face normal (CAD meshes with sharp edges; vertices stay shared, which keeps the
  /// vertex work of large meshes low).
  std::vector<Eigen::Vector3f> normals;
  std::vector<Eigen::Vector4f> rgba;       ///< empty (white) or one per position, 0..1
  std::vector<std::uint32_t> indices;      ///< 3 per triangle

  std::size_t num_triangles() const { return indices.size() / 3; }
  std::size_t num_vertices() const { return positions.size(); }

  bool faceted() const { return normals.empty(); }

  /// A faceted mesh (no normals) from an indexed one. `vertex_rgba` is empty or one colour
  /// per vertex. Triangles with an index out of range or no area are dropped.
  static MeshData faceted(const std::vector<Eigen::Vector3f>& vertices,
                              const std::vector<std::array<std::uint32_t, 3>>& triangles,
                              const std::vector<Eigen::Vector4f>& vertex_rgba = {});
};

}  // namespace periskin::render
