// The official iCub model (../shared/reference, CC BY-SA) rendered with its visual meshes
// through world::WorldScene: meshes are drawn at their links with their colours, and the
// depth of the robot's pixels is where the robot stands; simplified meshes (the cameras'
// level of detail) keep the silhouette, the depth and the colours of the full-resolution
// ones. Slow: ~400k triangles of meshes to load.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <algorithm>

#include "engine/render/egl_context.h"
#include "engine/render/png_file.h"
#include "engine/render/renderer.h"
#include "engine/robot/sim_robot.h"
#include "engine/world/physics_world.h"
#include "engine/world/world_scene.h"
#include "tests/support/test_paths.h"

namespace periskin::render {
namespace {

// The official model standing 0.6 m above the world origin, at q = 0.
std::unique_ptr<world::PhysicsWorld> official_world() {
  auto w = std::make_unique<world::PhysicsWorld>(world::PhysicsSpec{});
  world::RobotSpec r;
  r.name = "icub";
  r.urdf = test::shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf";
  r.X_WR = make_pose(Vec3(0, 0, 0.6));
  w->add_robot(r, {test::shared_dir() / "reference"});
  return w;
}

// Orientation of an optical frame looking along world +x (image right = +y, down = -z).
Mat3 looking_along_x() {
  Mat3 R;
  R.col(0) = Vec3(0, 1, 0);
  R.col(1) = Vec3(0, 0, -1);
  R.col(2) = Vec3(1, 0, 0);
  return R;
}

TEST(OfficialMeshes, RenderedAtTheirLinksWithTheirColours) {
  PERISKIN_REQUIRE_SHARED();
  EglContext ctx;
  Renderer renderer;
  const std::unique_ptr<world::PhysicsWorld> world = official_world();
  const world::PhysicsWorld& w = *world;
  world::WorldScene scene;
  scene.update(w);
  ASSERT_GT(scene.scene().items.size(), 20u);
  // A camera 1 m in front (-x) looking back at the robot (+x).
  const Mat3 R = looking_along_x();
  CameraView view;
  view.X_WC = make_pose(Vec3(-1.0, 0, 0.55), R);
  RenderTarget target(320, 240);
  scene.scene().background_rgb = Eigen::Vector3f(0, 0, 0);
  renderer.render(scene.scene(), view, target);
  EXPECT_GT(renderer.stats().triangles, 100000);
  const ColorImage c = target.read_color();
  const DepthImage d = target.read_depth();
  int robot_px = 0;
  std::set<int> colours;
  for (int j = 0; j < 240; ++j) {
    for (int i = 0; i < 320; ++i) {
      const float z = d.at(i, j);
      if (z == 0) continue;
      ++robot_px;
      EXPECT_GT(z, 0.7f);
      EXPECT_LT(z, 1.3f);
      const std::uint8_t* p = c.at(i, j);
      colours.insert((p[0] / 32) * 64 + (p[1] / 32) * 8 + p[2] / 32);
    }
  }
  EXPECT_GT(robot_px, 3000) << "the robot covers part of the image";
  EXPECT_GT(colours.size(), 5u) << "shaded, coloured meshes";
  // The head is in the upper part of the image, centred: the pixel straight at the head
  // link's origin is the robot.
  const Pose X_WH = w.frame_pose("icub", "head");
  const Vec3 p_C = view.X_WC.inverse() * X_WH.translation();
  const Eigen::Vector2d uv = view.intrinsics.project(p_C);
  EXPECT_GT(d.at(static_cast<int>(uv.x()), static_cast<int>(uv.y())), 0.0f);
  // Kept as a test artifact for people to look at.
  const auto artifacts = test::binary_dir() / "test_artifacts";
  std::filesystem::create_directories(artifacts);
  write_png(artifacts / "official_icub_front.png", c);
  std::cout << "official model: " << renderer.stats().triangles << " triangles, " << robot_px
            << " robot pixels, " << colours.size() << " colour bins\n";
}

struct Comparison {
  double iou = 0;             // of the robot masks (metric depth > 0)
  double mean_rgb_diff = 0;   // 0..255, over pixels of both masks
  double depth_p95_m = 0;     // 95th percentile of |z - z_full| over pixels of both masks
  int robot_px = 0;
};

Comparison compare(const ColorImage& c0, const DepthImage& d0, const ColorImage& c1,
                   const DepthImage& d1) {
  Comparison r;
  int both = 0, either = 0;
  double rgb = 0;
  std::vector<double> dz;
  for (int j = 0; j < d0.height; ++j) {
    for (int i = 0; i < d0.width; ++i) {
      const bool a = d0.at(i, j) > 0, b = d1.at(i, j) > 0;
      r.robot_px += a;
      either += a || b;
      if (!(a && b)) continue;
      ++both;
      for (int k = 0; k < 3; ++k) rgb += std::abs(int(c0.at(i, j)[k]) - int(c1.at(i, j)[k])) / 3.0;
      dz.push_back(std::abs(d0.at(i, j) - d1.at(i, j)));
    }
  }
  r.iou = either > 0 ? double(both) / either : 1.0;
  r.mean_rgb_diff = both > 0 ? rgb / both : 0.0;
  if (!dz.empty()) {
    std::sort(dz.begin(), dz.end());
    r.depth_p95_m = dz[dz.size() * 95 / 100];
  }
  return r;
}

// The cameras' levels of detail (0.5 px) against full resolution, the whole robot from 1 m
// and the left hand from 0.25 m (the near end of the paper's visual range), 320x240,
// fx = 257.34: robot masks, colours and depth.
TEST(OfficialMeshes, SimplifiedMeshesKeepSilhouetteDepthAndColours) {
  PERISKIN_REQUIRE_SHARED();
  EglContext ctx;
  Renderer renderer;
  const std::unique_ptr<world::PhysicsWorld> world = official_world();
  const world::PhysicsWorld& w = *world;
  world::WorldScene full;
  world::WorldSceneOptions o;
  o.mesh_lod_errors_m = world::WorldSceneOptions::camera_lod_errors_m();
  world::WorldScene lod(o);  // the camera plugin's default: lod_max_error_px = 0.5
  full.update(w);
  lod.update(w);
  full.scene().lod_max_error_px = 0;
  lod.scene().lod_max_error_px = 0.5;
  for (world::WorldScene* s : {&full, &lod}) s->scene().background_rgb = Eigen::Vector3f(0, 0, 0);
  // Camera looking along world +x from 1 m in front, and from 0.25 m in front of the hand.
  const Mat3 R = looking_along_x();
  const Vec3 p_hand = w.frame_pose("icub", "l_hand").translation();
  struct View {
    const char* what;
    Pose X_WC;
    double distance_m;
  };
  const View views[] = {{"whole robot at 1 m", make_pose(Vec3(-1.0, 0, 0.55), R), 1.0},
                        {"left hand at 0.25 m", make_pose(p_hand - Vec3(0.25, 0, 0), R), 0.25}};
  RenderTarget target(320, 240);
  std::filesystem::create_directories(test::binary_dir() / "test_artifacts");
  for (const auto& [what, X_WC, distance_m] : views) {
    CameraView view;
    view.X_WC = X_WC;
    renderer.render(full.scene(), view, target);
    const std::int64_t full_triangles = renderer.stats().triangles;
    const ColorImage c0 = target.read_color();
    const DepthImage d0 = target.read_depth();
    renderer.render(lod.scene(), view, target);
    const std::int64_t lod_triangles = renderer.stats().triangles;
    const ColorImage c1 = target.read_color();
    const DepthImage d1 = target.read_depth();
    const Comparison cmp = compare(c0, d0, c1, d1);
    lod.scene().lod_max_error_px = 1.0;  // for the record (not the default)
    renderer.render(lod.scene(), view, target);
    const std::int64_t lod1_triangles = renderer.stats().triangles;
    const Comparison cmp1 = compare(c0, d0, target.read_color(), target.read_depth());
    lod.scene().lod_max_error_px = 0.5;
    std::cout << what << " at 1 px: " << lod1_triangles << " triangles, mask IoU " << cmp1.iou
              << ", mean |rgb| difference " << cmp1.mean_rgb_diff << "/255, depth p95 "
              << cmp1.depth_p95_m * 1e3 << " mm\n";
    std::cout << what << ": " << full_triangles << " -> " << lod_triangles
              << " triangles, robot pixels " << cmp.robot_px << ", mask IoU " << cmp.iou
              << ", mean |rgb| difference " << cmp.mean_rgb_diff << "/255, depth p95 "
              << cmp.depth_p95_m * 1e3 << " mm\n";
    EXPECT_GT(cmp.robot_px, 2000) << what;
    EXPECT_LT(lod_triangles, full_triangles / 2) << what;
    EXPECT_GT(cmp.iou, 0.98) << what;
    EXPECT_LT(cmp.mean_rgb_diff, 8.0) << what;  // faceted shading of coarser triangles
    // Depth: within what one pixel spans at that distance.
    EXPECT_LT(cmp.depth_p95_m, distance_m / view.intrinsics.fx) << what;
    if (std::string(what).find("hand") != std::string::npos) {
      write_png(test::binary_dir() / "test_artifacts" / "official_icub_hand_full.png", c0);
      write_png(test::binary_dir() / "test_artifacts" / "official_icub_hand_lod.png", c1);
    }
  }
}

}  // namespace
}  // namespace periskin::render
