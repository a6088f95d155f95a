// TriangleMesh: an indexed triangle mesh in metres (what the loader makes of a mesh file,
// placed in its link's frame), with optional per-vertex colours.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/core/frames.h"

namespace periskin::robot {

struct TriangleMesh {
  std::vector<Vec3> vertices;                       // m
  std::vector<std::array<std::uint32_t, 3>> triangles;  // counter-clockwise seen from outside
  std::vector<Eigen::Vector4f> vertex_rgba;         // empty, or one per vertex (0..1)
  std::optional<Eigen::Vector4f> material_rgba;     // the file's first diffuse colour, if any

  std::size_t num_triangles() const { return triangles.size(); }
  /// Applies X to every vertex (and reverses the winding when X mirrors).
  void transform(const Pose& X);
};

}  // namespace periskin::robot
