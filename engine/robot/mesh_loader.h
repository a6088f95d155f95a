// Loading mesh files (STL binary/ASCII, COLLADA .dae, Wavefront .obj) into TriangleMesh
// through assimp.
//
// Conventions (measured on the official iCub model, see engine/robot/README.md):
// vertex coordinates are used as the file stores them, COLLADA <unit> is honoured, the
// COLLADA <up_axis> is NOT turned into a rotation (URDF tools place DAE meshes in the link
// frame as stored), node transforms are baked into the vertices, then the URDF <mesh scale>
// is applied by the caller.
#pragma once

#include <filesystem>
#include <string>

#include "engine/robot/triangle_mesh.h"

namespace periskin::robot {

/// True for the extensions load_mesh_file reads (.stl, .dae, .obj, any case).
bool is_supported_mesh_format(const std::filesystem::path& file);

/// Loads `file` (coordinates in the file's units after COLLADA <unit>, i.e. metres when the
/// file says so) scaled by `scale`. Throws core::InputError naming the file (and `context`,
/// e.g. "link 'x' visual 0 in robot.urdf") when it is missing, in an unsupported format,
/// unreadable, or has no triangles.
TriangleMesh load_mesh_file(const std::filesystem::path& file, const Vec3& scale,
                            const std::string& context);

}  // namespace periskin::robot
