// Tessellated primitives in their own frame G, centred on its origin (cylinders and capsules
// along +z), with smooth normals. Vertices lie on the exact surface; the silhouette of a
// sphere of radius r with `slices` segments is inside the true one by at most
// r (1 - cos(pi / slices)) (0.2 % of r at the default 48).
#pragma once

#include <Eigen/Core>

#include "engine/render/mesh_data.h"

namespace periskin::render {

MeshData make_sphere_mesh(double radius, int slices = 48, int stacks = 24);
/// Full edge lengths.
MeshData make_box_mesh(const Eigen::Vector3d& size);
/// Full length along z.
MeshData make_cylinder_mesh(double radius, double length, int slices = 32);
/// `length` between the centres of the two hemispherical caps.
MeshData make_capsule_mesh(double radius, double length, int slices = 32, int stacks = 16);

}  // namespace periskin::render
