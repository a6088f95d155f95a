// Collision shapes of links: primitives and simplified convex hulls of meshes.
#include "engine/robot/link_shape_builder.h"

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btShapeHull.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <algorithm>
#include <array>

#include "engine/core/error.h"

namespace periskin::robot {

namespace {

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }

btTransform bt(const Pose& X) {
  const Quat q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), bt(X.translation()));
}

// The distinct vertices of a mesh, in B.
std::vector<Vec3> distinct_points(const TriangleMesh& mesh, const Pose& X_BL) {
  std::vector<std::array<double, 3>> pts;
  pts.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    const Vec3 p = X_BL * v;
    pts.push_back({p.x(), p.y(), p.z()});
  }
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  std::vector<Vec3> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.emplace_back(p[0], p[1], p[2]);
  return out;
}

// A convex hull of the points: all of them when few, else btShapeHull's simplification.
std::unique_ptr<btConvexHullShape> hull_shape(const std::vector<Vec3>& points,
                                              const LinkShapeOptions& options) {
  auto shape = std::make_unique<btConvexHullShape>();
  if (static_cast<int>(points.size()) <= options.max_hull_vertices) {
    for (const auto& p : points) shape->addPoint(bt(p), false);
  } else {
    btConvexHullShape full;
    full.setMargin(0);  // btShapeHull samples support points including the margin
    for (const auto& p : points) full.addPoint(bt(p), false);
    full.recalcLocalAabb();
    btShapeHull simplified(&full);
    simplified.buildHull(0);
    for (int i = 0; i < simplified.numVertices(); ++i) {
      shape->addPoint(simplified.getVertexPointer()[i], false);
    }
  }
  shape->setMargin(options.margin);
  shape->recalcLocalAabb();
  return shape;
}

}  // namespace

std::unique_ptr<btCompoundShape> build_link_shape(
    const Link& link, const Pose& X_BL, const LinkShapeOptions& options,
    std::vector<std::unique_ptr<btCollisionShape>>& owned) {
  if (link.collisions.empty()) return nullptr;
  auto compound = std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false);
  for (std::size_t i = 0; i < link.collisions.size(); ++i) {
    const GeometryElement& e = link.collisions[i];
    const Geometry& g = e.geometry;
    std::unique_ptr<btCollisionShape> shape;
    btTransform X_BG = bt(X_BL * e.X_LG);
    switch (g.type) {
      case GeometryType::kBox: {
        const Vec3 half = 0.5 * g.box_size.cwiseAbs();
        auto box = std::make_unique<btBoxShape>(bt(half));
        box->setMargin(std::min(options.margin, 0.4 * half.minCoeff()));
        shape = std::move(box);
        break;
      }
      case GeometryType::kCylinder: {
        const double half_length = 0.5 * g.length;
        auto cyl = std::make_unique<btCylinderShapeZ>(btVector3(g.radius, g.radius, half_length));
        cyl->setMargin(std::min(options.margin, 0.4 * std::min(g.radius, half_length)));
        shape = std::move(cyl);
        break;
      }
      case GeometryType::kSphere:
        shape = std::make_unique<btSphereShape>(g.radius);
        break;
      case GeometryType::kMesh: {
        if (!e.mesh) {
          throw core::Error("link '" + link.name + "': collision mesh " + g.mesh_uri +
                            " was not loaded (LoadOptions::load_collision_meshes is off)");
        }
        // The mesh is already placed in L; its hull is built directly in B.
        shape = hull_shape(distinct_points(*e.mesh, X_BL), options);
        X_BG.setIdentity();
        break;
      }
    }
    compound->addChildShape(X_BG, shape.get());
    owned.push_back(std::move(shape));
  }
  return compound;
}

}  // namespace periskin::robot
