// TriangleMesh helpers.
#include "engine/robot/triangle_mesh.h"

#include <utility>

namespace periskin::robot {

void TriangleMesh::transform(const Pose& X) {
  for (auto& v : vertices) v = X * v;
  if (X.linear().determinant() < 0) {
    for (auto& t : triangles) std::swap(t[1], t[2]);
  }
}

}  // namespace periskin::robot
