// The official iCub model (../shared/reference/iCub, not shipped): loads with its
// package://iCub meshes (STL in mm, COLLADA), frames and Jacobians.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>

#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"
#include "tests/support/point_triangle_distance.h"
#include "tests/support/test_paths.h"

namespace periskin::robot {
namespace {

std::filesystem::path official_urdf() {
  return test::shared_dir() / "reference/iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf";
}

const RobotModel& official_model() {
  static const RobotModel model =
      load_robot_model(official_urdf(), {{test::shared_dir() / "reference"}});
  return model;
}

TEST(OfficialModel, LoadsWithEveryMesh) {
  PERISKIN_REQUIRE_SHARED();
  const auto t0 = std::chrono::steady_clock::now();
  const RobotModel& m = official_model();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  RecordProperty("load_seconds", std::to_string(seconds));
  EXPECT_EQ(m.num_urdf_links, 102);
  EXPECT_EQ(m.num_urdf_joints, 101);
  EXPECT_EQ(m.root_link, "root_link");
  EXPECT_TRUE(m.fixed_to_world);
  int meshes = 0, stl = 0, dae = 0;
  for (const auto& l : m.links) {
    for (const auto* list : {&l.visuals, &l.collisions}) {
      for (const auto& e : *list) {
        if (e.geometry.type != GeometryType::kMesh) continue;
        ++meshes;
        ASSERT_TRUE(e.mesh) << l.name << " " << e.geometry.mesh_uri;
        EXPECT_GT(e.mesh->num_triangles(), 0u) << e.geometry.mesh_uri;
        const auto ext = e.geometry.mesh_file.extension();
        stl += ext == ".stl";
        dae += ext == ".dae";
        // Every mesh in metres: no vertex farther than 0.5 m from its link frame.
        double far = 0;
        for (const auto& v : e.mesh->vertices) far = std::max(far, v.norm());
        EXPECT_LT(far, 0.5) << e.geometry.mesh_uri;
      }
    }
  }
  EXPECT_EQ(meshes, 158);
  EXPECT_EQ(stl, 72);
  EXPECT_EQ(dae, 86);
  std::cout << "official model: " << m.links.size() << " bodies, " << m.frames.size()
            << " frames, " << m.num_mesh_triangles() << " triangles, loaded in " << seconds
            << " s\n";
}

using test::point_triangle_distance;

// COLLADA meshes are used as stored (no Y_UP -> Z_UP rotation). LOADING-NOTES measured that
// this reading makes each finger touch its parent; turning every mesh +-90 deg about x (what
// a Y_UP -> Z_UP conversion would do) opens gaps of 13-17 mm. Metric: per finger, the smallest distance from a vertex of its COLLADA collision
// mesh to the surface of its parent's, at q = 0, in the root frame.
TEST(OfficialModel, ColladaMeshesTouchTheirParents) {
  PERISKIN_REQUIRE_SHARED();
  const RobotModel& m = official_model();
  const Kinematics k(m);
  const std::vector<Pose> X_RB = k.body_poses(k.zero_configuration());
  auto dae_collision = [&](int body) -> const GeometryElement* {
    for (const auto& e : m.links[body].collisions) {
      if (e.mesh && e.geometry.mesh_file.extension() == ".dae") return &e;
    }
    return nullptr;
  };
  double worst[3] = {0, 0, 0};  // as loaded, every mesh turned +90 deg, -90 deg about x
  int pairs = 0, coloured = 0;
  for (const auto& l : m.links) {
    for (const auto& e : l.visuals) coloured += e.mesh && !e.mesh->vertex_rgba.empty();
  }
  for (std::size_t b = 1; b < m.links.size(); ++b) {
    const int parent = m.joints[m.links[b].parent_joint].parent_link;
    const GeometryElement* child_mesh = dae_collision(static_cast<int>(b));
    const GeometryElement* parent_mesh = dae_collision(parent);
    if (!child_mesh || !parent_mesh) continue;
    ++pairs;
    for (int t = 0; t < 3; ++t) {
      const double angle = t == 0 ? 0.0 : (t == 1 ? M_PI / 2 : -M_PI / 2);
      const Mat3 turn = Eigen::AngleAxisd(angle, Vec3::UnitX()).toRotationMatrix();
      double gap = 1e9;
      for (const auto& v : child_mesh->mesh->vertices) {
        const Vec3 raw = child_mesh->X_LG.inverse() * v;
        const Vec3 p = X_RB[b] * (child_mesh->X_LG * (turn * raw));
        const auto& pm = *parent_mesh->mesh;
        const Pose X_RG = X_RB[parent] * parent_mesh->X_LG;  // parent mesh, turned alike
        auto place = [&](std::uint32_t i) { return Vec3(X_RG * (turn * (parent_mesh->X_LG.inverse() * pm.vertices[i]))); };
        for (const auto& tri : pm.triangles) {
          gap = std::min(gap, point_triangle_distance(p, place(tri[0]), place(tri[1]), place(tri[2])));
        }
      }
      worst[t] = std::max(worst[t], gap);
    }
  }
  EXPECT_GE(pairs, 30);
  EXPECT_LT(worst[0], 0.005);  // low-poly collision meshes: 3.3 mm measured
  EXPECT_LT(2 * worst[0], worst[1]);
  EXPECT_LT(2 * worst[0], worst[2]);
  EXPECT_GT(coloured, 0);
  std::cout << pairs << " finger/parent COLLADA pairs, largest gap: as loaded " << worst[0] * 1000
            << " mm, turned +90 deg " << worst[1] * 1000 << " mm, -90 deg " << worst[2] * 1000 << " mm; "
            << coloured << " visuals with vertex colours\n";
}

TEST(OfficialModel, DhFramesAndJacobians) {
  PERISKIN_REQUIRE_SHARED();
  const Kinematics k(official_model());
  EXPECT_EQ(k.num_dofs(), 75);
  for (const char* f : {"l_forearm_dh_frame", "l_hand_dh_frame", "r_hand_dh_frame", "l_eye", "r_eye"}) {
    EXPECT_TRUE(k.has_frame(f)) << f;
  }
  // Left hand is at -y (root: x backward, y right, z up).
  EXPECT_LT(k.frame_pose(k.zero_configuration(), "l_hand_dh_frame").translation().y(), -0.05);
  EXPECT_GT(k.frame_pose(k.zero_configuration(), "r_hand_dh_frame").translation().y(), 0.05);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int n = 0; n < 5; ++n) {
    Eigen::VectorXd q = k.zero_configuration();
    for (int i = 0; i < q.size(); ++i) {
      q[i] = k.dof_lower()[i] + u(rng) * (k.dof_upper()[i] - k.dof_lower()[i]);
    }
    const Vec3 p(0.01, 0.02, -0.01);
    const Eigen::MatrixXd J = k.point_jacobian(q, "l_hand_dh_frame", p);
    Eigen::MatrixXd J_fd(3, k.num_dofs());
    for (int i = 0; i < k.num_dofs(); ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += 1e-6;
      qm[i] -= 1e-6;
      J_fd.col(i) = (k.frame_pose(qp, "l_hand_dh_frame") * p - k.frame_pose(qm, "l_hand_dh_frame") * p) / 2e-6;
    }
    EXPECT_LT((J - J_fd).norm() / J.norm(), 1e-6);
  }
}

}  // namespace
}  // namespace periskin::robot
