// Scene: what the renderer draws, independent of any GL context (the eye cameras' EGL
// context and a viewer's window share it): mesh instances placed in the world frame W, a
// directional light and the background.
//
// An item draws `mesh` (in its frame G), or one of its coarser levels of detail, at X_WG with colour = vertex colour (white when the
// mesh has none) x rgba. Alpha is kept but not blended: everything is drawn opaque.
// world::WorldScene (engine/world/world_scene.h) builds and updates a Scene from a
// PhysicsWorld; tests and tools may fill one by hand.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "engine/core/frames.h"
#include "engine/render/mesh_data.h"

namespace periskin::render {

/// A coarser version of an item's mesh (mesh_simplify.h), within max_error_m of it.
struct MeshLevel {
  double max_error_m = 0;
  std::shared_ptr<const MeshData> mesh;
};

struct SceneItem {
  std::string name;  ///< e.g. "ball", "icub/l_hand/palm" (for tools and debugging)
  std::shared_ptr<const MeshData> mesh;
  /// Levels of detail, by increasing max_error_m (may be empty): the renderer draws the
  /// coarsest whose error, seen at the item's nearest possible depth (of the mesh's
  /// bounding box), is at most
  /// Scene::lod_max_error_px pixels, else `mesh`.
  std::vector<MeshLevel> levels;
  Pose X_WG = Pose::Identity();
  Eigen::Vector4f rgba{1, 1, 1, 1};
  bool visible = true;
  /// false: drawn unlit (its colour exactly, as with Scene::lighting off), e.g. the viewer's
  /// taxel markers, whose colours encode values.
  bool lit = true;
};

/// A directional light: `direction_W` points from the scene towards the light (any length).
/// Shading is ambient + diffuse * max(0, n . l), two-sided.
struct Light {
  Vec3 direction_W{-0.4, -0.3, 1.0};
  float ambient = 0.4f;
  float diffuse = 0.6f;
};

struct Scene {
  std::vector<SceneItem> items;
  Light light;
  Eigen::Vector3f background_rgb{0.62f, 0.66f, 0.70f};
  /// Unlit: every pixel is its item's colour exactly (for colour-marker tests).
  bool lighting = true;
  /// Largest error (px) allowed to an item's level of detail; 0: always full resolution.
  double lod_max_error_px = 0.5;

  int add(SceneItem item) {
    items.push_back(std::move(item));
    return static_cast<int>(items.size()) - 1;
  }
};

}  // namespace periskin::render
