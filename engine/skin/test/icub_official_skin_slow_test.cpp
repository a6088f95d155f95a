// The official iCub skin position files (../shared/reference/icub-skin/positions: forearm V2,
// hand V2_1, torso, arm_mesh), attached to the official model iCubGazeboV2_5_visuomanip at
// *_forearm_dh_frame, *_hand_dh_frame, chest and *_upper_arm with the icub-skin README
// offsets, lie on that model's meshes at q = 0: our own point-to-mesh distance (exact
// point-triangle distance to every visual mesh, loaded by engine/robot) agrees with the
// reference column dist_to_mesh_mm, and is < 3 mm wherever the reference says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"
#include "engine/skin/skin_layout.h"
#include "tests/support/test_paths.h"

namespace periskin::skin {
namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The visual meshes of the model at q = 0, in the root frame R, with bounding boxes.
struct PlacedMesh {
  std::vector<Vec3> v;
  const robot::TriangleMesh* mesh = nullptr;
  Vec3 lo, hi;
};

std::vector<PlacedMesh> meshes_at_zero(const robot::RobotModel& m, const robot::Kinematics& kin) {
  const auto X_RB = kin.body_poses(kin.zero_configuration());
  std::vector<PlacedMesh> out;
  for (size_t b = 0; b < m.links.size(); ++b) {
    for (const auto& e : m.links[b].visuals) {
      if (!e.mesh) continue;
      PlacedMesh pm;
      pm.mesh = e.mesh.get();
      pm.lo = Vec3::Constant(1e9);
      pm.hi = Vec3::Constant(-1e9);
      for (const auto& x : e.mesh->vertices) {  // vertices are in the link frame (X_LG applied)
        pm.v.push_back(X_RB[b] * x);
        pm.lo = pm.lo.cwiseMin(pm.v.back());
        pm.hi = pm.hi.cwiseMax(pm.v.back());
      }
      out.push_back(std::move(pm));
    }
  }
  return out;
}

double distance_to_meshes(const std::vector<PlacedMesh>& meshes, const Vec3& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& m : meshes) {
    const Vec3 d = (m.lo - p).cwiseMax(p - m.hi).cwiseMax(0.0);
    if (d.norm() >= best) continue;
    for (const auto& t : m.mesh->triangles)
      best = std::min(best, (closest_on_triangle(p, m.v[t[0]], m.v[t[1]], m.v[t[2]]) - p).norm());
  }
  return best;
}

// taxel id -> dist_to_mesh_mm of a urdf-frames CSV.
std::map<int, double> reference_distances(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::map<int, double> out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (f.size() >= 14) out[std::stoi(f[2])] = std::stod(f[13]) * 1e-3;
  }
  return out;
}

struct Case {
  const char* file;
  const char* csv;
  const char* frame;
  Pose X_FP;
  bool normalize;
};

TEST(skin_icub_official, TaxelsLieOnTheOfficialMeshes) {
  PERISKIN_REQUIRE_SHARED();
  const auto ref = test::shared_dir() / "reference";
  robot::ModelSearchPath search;
  search.dirs.push_back(ref);
  robot::LoadOptions lo;
  lo.load_collision_meshes = false;
  const auto model = robot::load_robot_model(ref / "iCub/robots/iCubGazeboV2_5_visuomanip/model.urdf", search, lo);
  const robot::Kinematics kin(model);
  const auto meshes = meshes_at_zero(model, kin);
  ASSERT_FALSE(meshes.empty());
  const Case cases[] = {
      {"left_forearm_V2.txt", "left_forearm_V2_urdf.csv", "l_forearm_dh_frame", Pose::Identity(), false},
      {"right_forearm_V2.txt", "right_forearm_V2_urdf.csv", "r_forearm_dh_frame", Pose::Identity(), false},
      {"left_hand_V2_1.txt", "left_hand_V2_1_urdf.csv", "l_hand_dh_frame", Pose::Identity(), false},
      {"right_hand_V2_1.txt", "right_hand_V2_1_urdf.csv", "r_hand_dh_frame", Pose::Identity(), false},
      {"torso.txt", "torso_urdf.csv", "chest", make_pose(Vec3(0, 0.1433, 0.002313), rotation_from_rpy(Vec3(0, -M_PI / 2, 0))),
       false},
      {"left_arm_mesh.txt", "left_arm_mesh_urdf.csv", "l_upper_arm",
       make_pose(Vec3(0.0002, -0.00073, 0.07198), rotation_from_rpy(Vec3(-M_PI / 2, 0, 0))), true},
      {"right_arm_mesh.txt", "right_arm_mesh_urdf.csv", "r_upper_arm",
       make_pose(Vec3(0.0002, 0.00073, 0.07198), rotation_from_rpy(Vec3(M_PI / 2, 0, -M_PI))), true},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    LayoutOptions o;
    o.normalize_normals = c.normalize;
    const auto layout = load_skin_layout(ref / "icub-skin/positions" / c.file, o);
    const auto csv = reference_distances(ref / "icub-skin/urdf-frames" / c.csv);
    ASSERT_TRUE(kin.has_frame(c.frame));
    const Pose X_RP = kin.frame_pose(kin.zero_configuration(), c.frame) * c.X_FP;
    std::vector<double> ours, diff;
    int within = 0, reference_within = 0;
    for (const auto& t : layout.taxels()) {
      const double d = distance_to_meshes(meshes, X_RP * t.p_PT);
      ASSERT_TRUE(csv.count(t.id)) << t.id;
      const double r = csv.at(t.id);
      ours.push_back(d);
      diff.push_back(std::abs(d - r));
      if (r < 3e-3) {
        ++reference_within;
        EXPECT_LT(d, 3e-3) << "taxel " << t.id << " (reference " << r << " m)";
      }
      within += d < 3e-3;
    }
    std::sort(ours.begin(), ours.end());
    std::sort(diff.begin(), diff.end());
    const double median = ours[ours.size() / 2], p90 = ours[ours.size() * 9 / 10];
    const double diff_p95 = diff[diff.size() * 95 / 100], diff_max = diff.back();
    // Our distances are the reference's (it rounds to 0.01 mm; meshes and frames the same).
    EXPECT_LT(diff_p95, 0.3e-3);
    std::printf("%-22s %3zu taxels: distance to the mesh median %.2f mm, p90 %.2f mm, max %.2f mm; "
                "%d < 3 mm (reference: %d); |ours - reference| p95 %.3f mm, max %.3f mm\n",
                c.file, ours.size(), 1e3 * median, 1e3 * p90, 1e3 * ours.back(), within, reference_within,
                1e3 * diff_p95, 1e3 * diff_max);
  }
}

}  // namespace
}  // namespace periskin::skin
