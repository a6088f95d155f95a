// Tessellated primitives in their own frame G, centred on its origin (cylinders and capsules
// along +z), with smooth normals. Vertices lie on the exact surface; the silhouette of a
// sphere of radius r with `slices` segments is inside the true one by at most
// r (1 - cos(pi / slices)) (0.05 % of r at the default 96).
#pragma once

#include <Eigen/Core>

#include "engine/render/mesh_data.h"

namespace periskin::render {

MeshData make_sphere_mesh(double radius, int slices = 96, int stacks = 48);
/// Full edge lengths.
MeshData make_box_mesh(const Eigen::Vector3d& size);
/// Full length along z.
MeshData make_cylinder_mesh(double radius, double length, int slices = 48);
/// `length` between the centres of the two hemispherical caps.
MeshData make_capsule_mesh(double radius, double length, int slices = 48, int stacks = 24);

}  // namespace periskin::render
