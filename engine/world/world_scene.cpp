#include "engine/world/world_scene.h"

#include <algorithm>
#include <functional>
#include <sstream>

#include "engine/render/mesh_simplify.h"
#include "engine/render/primitive_meshes.h"
#include "engine/robot/sim_robot.h"

namespace periskin::world {
namespace {

std::string key_of(const char* kind, std::initializer_list<double> values) {
  std::ostringstream s;
  s.precision(17);
  s << kind;
  for (double v : values) s << ' ' << v;
  return s.str();
}

}  // namespace

WorldScene::WorldScene(WorldSceneOptions options) : options_(std::move(options)) {}
WorldScene::~WorldScene() = default;

std::shared_ptr<const render::MeshData> WorldScene::primitive(
    const std::string& key, const std::function<render::MeshData()>& make) {
  auto it = meshes_.find(key);
  if (it != meshes_.end()) return it->second;
  auto mesh = std::make_shared<const render::MeshData>(make());
  meshes_.emplace(key, mesh);
  return mesh;
}

const std::vector<render::MeshLevel>& WorldScene::levels_of(
    const std::string& key, const std::shared_ptr<const render::MeshData>& mesh) {
  auto it = levels_.find(key);
  if (it != levels_.end()) return it->second;
  std::vector<render::MeshLevel> levels;
  if (!options_.mesh_lod_errors_m.empty()) {
    std::vector<render::MeshData> meshes =
        render::simplify_mesh_levels(*mesh, options_.mesh_lod_errors_m);
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      levels.push_back({options_.mesh_lod_errors_m[i],
                        std::make_shared<const render::MeshData>(std::move(meshes[i]))});
    }
  }
  return levels_.emplace(key, std::move(levels)).first->second;
}

void WorldScene::rebuild(const PhysicsWorld& world) {
  scene_.items.clear();
  placed_.clear();
  object_ids_.clear();
  auto hidden = [&](const std::string& name) {
    return std::find(options_.hidden.begin(), options_.hidden.end(), name) != options_.hidden.end();
  };
  if (options_.objects) {
    for (const BodyId id : world.body_ids()) {
      const BodyInfo& info = world.info(id);
      if (info.kind != BodyKind::kObject) continue;
      object_ids_.push_back(id);
      if (hidden(info.name)) continue;
      const ShapeSpec& s = info.shape;
      std::shared_ptr<const render::MeshData> mesh;
      switch (s.type) {
        case ShapeType::kSphere:
          mesh = primitive(key_of("sphere", {s.radius}), [&] { return render::make_sphere_mesh(s.radius); });
          break;
        case ShapeType::kBox:
          mesh = primitive(key_of("box", {s.size.x(), s.size.y(), s.size.z()}),
                           [&] { return render::make_box_mesh(s.size); });
          break;
        case ShapeType::kCylinder:
          mesh = primitive(key_of("cylinder", {s.radius, s.length}),
                           [&] { return render::make_cylinder_mesh(s.radius, s.length); });
          break;
        case ShapeType::kCapsule:
          mesh = primitive(key_of("capsule", {s.radius, s.length}),
                           [&] { return render::make_capsule_mesh(s.radius, s.length); });
          break;
      }
      render::SceneItem item;
      item.name = info.name;
      item.mesh = mesh;
      item.rgba = info.rgba.cast<float>();
      placed_.push_back({scene_.add(std::move(item)), id, "", -1, Pose::Identity()});
    }
  }
  robot_names_ = world.robot_names();
  if (options_.robots) {
    for (const std::string& rname : robot_names_) {
      const robot::SimRobot& r = world.robot(rname);
      const robot::RobotModel& model = r.model();
      for (int li = 0; li < static_cast<int>(model.links.size()); ++li) {
        const robot::Link& link = model.links[li];
        if (hidden(rname + "/" + link.name)) continue;
        int vi = 0;
        for (const robot::GeometryElement& v : link.visuals) {
          const robot::Geometry& g = v.geometry;
          render::SceneItem item;
          item.name = rname + "/" + link.name + "/" + (v.name.empty() ? std::to_string(vi) : v.name);
          ++vi;
          Eigen::Vector4d rgba(0.7, 0.7, 0.7, 1.0);
          Pose X_LG = v.X_LG;
          switch (g.type) {
            case robot::GeometryType::kSphere:
              item.mesh = primitive(key_of("sphere", {g.radius}), [&] { return render::make_sphere_mesh(g.radius); });
              break;
            case robot::GeometryType::kBox:
              item.mesh = primitive(key_of("box", {g.box_size.x(), g.box_size.y(), g.box_size.z()}),
                                    [&] { return render::make_box_mesh(g.box_size); });
              break;
            case robot::GeometryType::kCylinder:
              item.mesh = primitive(key_of("cylinder", {g.radius, g.length}),
                                    [&] { return render::make_cylinder_mesh(g.radius, g.length); });
              break;
            case robot::GeometryType::kMesh: {
              if (!v.mesh) continue;  // visual meshes not loaded
              X_LG = Pose::Identity();  // the loaded mesh is already placed in L
              std::ostringstream key;
              key << "mesh " << static_cast<const void*>(v.mesh.get());
              const robot::TriangleMesh& tm = *v.mesh;
              item.mesh = primitive(key.str(), [&] {
                std::vector<Eigen::Vector3f> vertices;
                vertices.reserve(tm.vertices.size());
                for (const Vec3& p : tm.vertices) vertices.push_back(p.cast<float>());
                return render::MeshData::faceted(vertices, tm.triangles, tm.vertex_rgba);
              });
              item.levels = levels_of(key.str(), item.mesh);
              if (!tm.vertex_rgba.empty()) {
                rgba = Eigen::Vector4d::Ones();
              } else if (v.rgba) {
                rgba = *v.rgba;
              } else if (tm.material_rgba) {
                rgba = tm.material_rgba->cast<double>();
              }
              break;
            }
          }
          if (g.type != robot::GeometryType::kMesh && v.rgba) rgba = *v.rgba;
          item.rgba = rgba.cast<float>();
          placed_.push_back({scene_.add(std::move(item)), -1, rname, li, X_LG});
        }
      }
    }
  }
  built_ = true;
}

void WorldScene::update(const PhysicsWorld& world) {
  bool stale = !built_ || world.robot_names() != robot_names_;
  if (!stale && options_.objects) {
    std::vector<BodyId> ids;
    for (const BodyId id : world.body_ids()) {
      if (world.info(id).kind == BodyKind::kObject) ids.push_back(id);
    }
    stale = ids != object_ids_;
  }
  if (stale) rebuild(world);
  std::map<std::string, std::vector<Pose>> link_poses;
  for (const std::string& rname : robot_names_) link_poses[rname] = world.robot(rname).link_poses();
  for (const Placed& p : placed_) {
    render::SceneItem& item = scene_.items[p.item];
    if (p.body >= 0) {
      item.X_WG = world.pose(p.body);
    } else {
      item.X_WG = link_poses[p.robot][p.link] * p.X_LG;
    }
  }
}

std::vector<int> WorldScene::items_of(const std::string& name) const {
  std::vector<int> out;
  for (const Placed& p : placed_) {
    const std::string& item_name = scene_.items[p.item].name;
    if (item_name == name || item_name.rfind(name + "/", 0) == 0) out.push_back(p.item);
  }
  return out;
}

}  // namespace periskin::world
