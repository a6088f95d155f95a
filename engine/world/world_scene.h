// WorldScene: the render::Scene of a PhysicsWorld — every world object as its primitive
// with its colour, and every robot's visual geometry (URDF <visual> primitives and meshes,
// with their materials and vertex colours) at its link's pose. It reads only the
// PhysicsWorld API (poses, body infos, robots' link poses), never Bullet.
//
// Colours of robot visuals: a mesh's per-vertex colours when it has them, else the URDF
// material colour, else the mesh file's diffuse colour, else grey (0.7).
//
// Robot visual meshes may get coarser levels of detail at build
// (WorldSceneOptions::mesh_lod_errors_m), drawn where their error is under a pixel budget.
//
// update() before each render: new and removed objects are picked up, every pose is
// refreshed. Meshes are built once and shared (their GPU copies are reused across updates).
#pragma once

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "engine/render/scene.h"
#include "engine/world/physics_world.h"

namespace periskin::world {

struct WorldSceneOptions {
  bool objects = true;
  bool robots = true;
  /// Bodies (objects or "<robot>/<link>") not drawn.
  std::vector<std::string> hidden;
  /// Levels of detail of robot visual meshes (m, ascending): each mesh is simplified once,
  /// at build, to within each of these errors (render::simplify_mesh_levels); the renderer
  /// picks one per view (render::Scene::lod_max_error_px). Empty: full resolution only.
  /// Primitives are never simplified.
  std::vector<double> mesh_lod_errors_m;

  /// The cameras' ladder: 0.25 to 8 mm in steps of sqrt(2) (a level's error is within a
  /// factor sqrt(2) of any budget in that range).
  static std::vector<double> camera_lod_errors_m() {
    std::vector<double> e;
    for (int k = 0; k <= 10; ++k) e.push_back(0.00025 * std::pow(2.0, 0.5 * k));
    return e;
  }
};

class WorldScene {
 public:
  explicit WorldScene(WorldSceneOptions options = {});
  ~WorldScene();

  /// Brings the scene up to date with `world` (bodies added or removed, poses).
  void update(const PhysicsWorld& world);

  const render::Scene& scene() const { return scene_; }
  render::Scene& scene() { return scene_; }
  /// Items drawing body `name` (an object, or "<robot>/<link>"), for tools and tests.
  std::vector<int> items_of(const std::string& name) const;

 private:
  struct Placed {
    int item;
    BodyId body = -1;     // objects
    std::string robot;    // robot visuals
    int link = -1;
    Pose X_LG = Pose::Identity();
  };
  void rebuild(const PhysicsWorld& world);
  std::shared_ptr<const render::MeshData> primitive(const std::string& key,
                                                    const std::function<render::MeshData()>& make);
  const std::vector<render::MeshLevel>& levels_of(const std::string& key,
                                                  const std::shared_ptr<const render::MeshData>& mesh);

  WorldSceneOptions options_;
  render::Scene scene_;
  std::vector<Placed> placed_;
  std::vector<BodyId> object_ids_;  // objects in the scene, ascending
  std::vector<std::string> robot_names_;
  std::map<std::string, std::shared_ptr<const render::MeshData>> meshes_;
  std::map<std::string, std::vector<render::MeshLevel>> levels_;  // of meshes_ entries
  bool built_ = false;
};

}  // namespace periskin::world
