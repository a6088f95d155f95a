// The official iCub skin files attached with the fixed offsets of the icub-skin reference
// (frame plus X_FP) reproduce the reference's taxels expressed in the URDF frames
// (urdf-frames/*_urdf.csv): positions within 1 mm, normals within 1 degree.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "engine/skin/skin_attachment.h"
#include "engine/skin/skin_layout.h"
#include "tests/support/test_paths.h"

namespace periskin::skin {
namespace {

struct Row {
  int id;
  std::string frame;
  Vec3 p, n;
};

std::vector<Row> read_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string x;
    while (std::getline(ss, x, ',')) f.push_back(x);
    if (f.size() < 13) continue;
    rows.push_back({std::stoi(f[2]), f[6], Vec3(std::stod(f[7]), std::stod(f[8]), std::stod(f[9])),
                    Vec3(std::stod(f[10]), std::stod(f[11]), std::stod(f[12]))});
  }
  return rows;
}

void check(const char* file, const char* csv, const char* frame, const Pose& X_FP, bool normalize) {
  SCOPED_TRACE(file);
  const auto ref = test::shared_dir() / "reference/icub-skin";
  LayoutOptions o;
  o.normalize_normals = normalize;
  const auto layout = load_skin_layout(ref / "positions" / file, o);
  const auto rows = read_csv(ref / "urdf-frames" / csv);
  ASSERT_EQ(rows.size(), layout.taxels().size());
  double worst_p = 0, worst_n = 0;
  for (const auto& r : rows) {
    EXPECT_EQ(r.frame, frame);
    const int i = layout.index_of(r.id);
    ASSERT_GE(i, 0) << r.id;
    const auto& t = layout.taxels()[static_cast<size_t>(i)];
    worst_p = std::max(worst_p, (X_FP * t.p_PT - r.p).norm());
    if (r.n.norm() > 0.5) {
      const double c = std::clamp((X_FP.linear() * t.n_P).dot(r.n.normalized()), -1.0, 1.0);
      worst_n = std::max(worst_n, std::acos(c));
    }
  }
  EXPECT_LT(worst_p, 1e-3);
  EXPECT_LT(worst_n, M_PI / 180);
}

TEST(skin_icub_attachment, OfficialFilesInUrdfFrames) {
  PERISKIN_REQUIRE_SHARED();
  // Forearms and hands: the numbers are in the *_dh_frame itself (identity offset).
  check("left_forearm_V2.txt", "left_forearm_V2_urdf.csv", "l_forearm_dh_frame", Pose::Identity(), false);
  check("right_forearm_V2.txt", "right_forearm_V2_urdf.csv", "r_forearm_dh_frame", Pose::Identity(), false);
  check("left_hand_V2_1.txt", "left_hand_V2_1_urdf.csv", "l_hand_dh_frame", Pose::Identity(), false);
  check("right_hand_V2_1.txt", "right_hand_V2_1_urdf.csv", "r_hand_dh_frame", Pose::Identity(), false);
  // Torso: chest <- iCubTorso H2; upper arms: *_upper_arm <- iKin H5 (icub-skin README).
  check("torso.txt", "torso_urdf.csv", "chest",
        make_pose(Vec3(0, 0.1433, 0.002313), rotation_from_rpy(Vec3(0, -M_PI / 2, 0))), false);
  check("left_arm_mesh.txt", "left_arm_mesh_urdf.csv", "l_upper_arm",
        make_pose(Vec3(0.0002, -0.00073, 0.07198), rotation_from_rpy(Vec3(-M_PI / 2, 0, 0))), true);
  check("right_arm_mesh.txt", "right_arm_mesh_urdf.csv", "r_upper_arm",
        make_pose(Vec3(0.0002, 0.00073, 0.07198), rotation_from_rpy(Vec3(M_PI / 2, 0, -M_PI))), true);
}

}  // namespace
}  // namespace periskin::skin
