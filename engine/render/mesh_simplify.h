// Mesh simplification for the cameras: quadric-error edge collapse (Garland & Heckbert 1997,
// "Surface simplification using quadric error metrics") with a geometric error bound.
//
// Every vertex carries the planes of the input triangles it has absorbed, as the sum of
// their (unweighted) squared-distance quadrics. An edge u-v collapses into one of its end
// vertices (half-edge collapse: output vertices are input vertices, with their colours and
// normals) when the root-mean-square distance from there to all planes of both is at most
// max_error_m: every output vertex lies, in the RMS sense, within max_error_m of the planes
// of the input triangles merged into it (a single plane may be farther; the renderer's
// tests bound what that does to silhouettes and depth). Open borders carry extra planes
// through the border edge, perpendicular to its triangle, so outlines of open sheets stay
// put too. A collapse is
// refused when it would flip or degenerate a triangle, or merge vertices of different
// colours (colour borders stay sharp). Cheapest collapses go first.
//
// Input vertices at the same position (and colour) are welded first. Deterministic: the
// output depends only on the input and max_error_m.
#pragma once

#include <vector>

#include "engine/render/mesh_data.h"

namespace periskin::render {

/// The mesh simplified to within `max_error_m` (m, RMS) of its triangles' planes, as above;
/// `max_error_m` <= 0 returns the mesh unchanged.
MeshData simplify_mesh(const MeshData& mesh, double max_error_m);

/// Levels of detail in one pass: the mesh simplified to within each of `max_errors_m`
/// (ascending, > 0; otherwise core::Error), each level continuing the previous one's
/// collapses; level i equals simplify_mesh(mesh, max_errors_m[i]).
std::vector<MeshData> simplify_mesh_levels(const MeshData& mesh,
                                           const std::vector<double>& max_errors_m);

}  // namespace periskin::render
