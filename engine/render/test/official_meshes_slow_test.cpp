// The official iCub model (../shared/reference, CC BY-SA) rendered with its visual meshes
// through world::WorldScene: meshes are drawn at their links with their colours, and the
// depth of the robot's pixels is where the robot stands. Slow: ~400k triangles of meshes
// to load.
#include <gtest/gtest.h>

#include <set>

#include "engine/render/egl_context.h"
#include "engine/render/png_file.h"
#include "engine/render/renderer.h"
#include "engine/robot/sim_robot.h"
#include "engine/world/physics_world.h"
#include "engine/world/world_scene.h"
#include "tests/support/test_paths.h"

namespace periskin::render {
namespace {

TEST(OfficialMeshes, RenderedAtTheirLinksWithTheirColours) {
  PERISKIN_REQUIRE_SHARED();
  EglContext ctx;
  Renderer renderer;
  world::PhysicsWorld w(world::PhysicsSpec{});
  world::RobotSpec r;
  r.name = "icub";
  r.urdf = test::shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf";
  r.X_WR = make_pose(Vec3(0, 0, 0.6));
  w.add_robot(r, {test::shared_dir() / "reference"});
  world::WorldScene scene;
  scene.update(w);
  ASSERT_GT(scene.scene().items.size(), 20u);
  // A camera 1 m in front (-x) looking back at the robot (+x).
  Mat3 R;
  R.col(0) = Vec3(0, 1, 0);
  R.col(1) = Vec3(0, 0, -1);
  R.col(2) = Vec3(1, 0, 0);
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

}  // namespace
}  // namespace periskin::render
