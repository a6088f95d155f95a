// robots/icub/skin (tools/robots/generate_icub_skin.py): the committed files are the
// generator's output byte for byte; every taxel lies on robots/icub's own collision
// primitives at q = 0 (analytic point-to-primitive distance < 1 mm) with an outward normal;
// ids and representatives follow iCub's conventions (forearm: 24 modules 12k..12k+11,
// representative 12k+3, thermal pads 6 and 10; palm: 44 taxels in 5 regions).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/robot/kinematics.h"
#include "engine/robot/robot_model.h"
#include "engine/skin/skin_layout.h"
#include "tests/support/test_paths.h"

namespace periskin::skin {
namespace {

struct PartFile {
  const char* file;
  const char* frame;
  int channels;
  int taxels;
};

const PartFile kParts[] = {
    {"left_forearm.txt", "l_forearm_dh_frame", 384, 240}, {"right_forearm.txt", "r_forearm_dh_frame", 384, 240},
    {"left_hand.txt", "l_hand_dh_frame", 192, 44},        {"right_hand.txt", "r_hand_dh_frame", 192, 44},
    {"left_upper_arm.txt", "l_upper_arm", 768, 450},      {"right_upper_arm.txt", "r_upper_arm", 768, 450},
    {"torso.txt", "chest", 768, 560},
};

std::filesystem::path skin_dir() { return test::source_dir() / "robots/icub/skin"; }

// Signed distance from p_G (in the primitive's frame G) to a box, cylinder (axis z) or
// sphere centred at G's origin: < 0 inside.
double signed_distance(const robot::Geometry& g, const Vec3& p) {
  switch (g.type) {
    case robot::GeometryType::kSphere:
      return p.norm() - g.radius;
    case robot::GeometryType::kBox: {
      const Vec3 d = p.cwiseAbs() - g.box_size / 2;
      return d.maxCoeff() <= 0 ? d.maxCoeff() : d.cwiseMax(0.0).norm();
    }
    case robot::GeometryType::kCylinder: {
      const double dr = std::hypot(p.x(), p.y()) - g.radius, dz = std::abs(p.z()) - g.length / 2;
      return (dr <= 0 && dz <= 0) ? std::max(dr, dz) : std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
    }
    default:
      return std::numeric_limits<double>::infinity();
  }
}

// Every collision primitive of the model at q = 0, placed in the root frame R.
struct Primitive {
  std::string body;
  Pose X_GR;
  robot::Geometry g;
};

std::vector<Primitive> primitives_at_zero(const robot::RobotModel& m, const robot::Kinematics& kin) {
  const auto X_RB = kin.body_poses(kin.zero_configuration());
  std::vector<Primitive> out;
  for (size_t b = 0; b < m.links.size(); ++b) {
    for (const auto& c : m.links[b].collisions) out.push_back({m.links[b].name, (X_RB[b] * c.X_LG).inverse(), c.geometry});
  }
  return out;
}

TEST(skin_icub_generated, CommittedFilesAreUpToDate) {
  if (std::system("python3 --version > /dev/null 2>&1") != 0) GTEST_SKIP() << "python3 not found";
  const std::string cmd = "python3 '" + (test::source_dir() / "tools/robots/generate_icub_skin.py").string() +
                          "' --check --output '" + skin_dir().string() + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(skin_icub_generated, TaxelsLieOnCollisionSurfacesWithOutwardNormals) {
  const auto model = robot::load_robot_model(test::source_dir() / "robots/icub/icub.urdf");
  const robot::Kinematics kin(model);
  const auto prims = primitives_at_zero(model, kin);
  int total = 0;
  double worst = 0, worst_out = std::numeric_limits<double>::infinity();
  for (const auto& part : kParts) {
    SCOPED_TRACE(part.file);
    const auto layout = load_skin_layout(skin_dir() / part.file);
    EXPECT_EQ(layout.frame_name(), part.frame);
    ASSERT_TRUE(kin.has_frame(part.frame));
    EXPECT_EQ(layout.channels(), part.channels);
    EXPECT_EQ(layout.num_sensing(), part.taxels);
    const Pose X_RF = kin.frame_pose(kin.zero_configuration(), part.frame);
    for (const auto& t : layout.taxels()) {
      const Vec3 p_R = X_RF * t.p_PT, n_R = X_RF.linear() * t.n_P;
      // On the nearest surface, and 1 mm along the normal outside every primitive.
      double d = std::numeric_limits<double>::infinity(), out = d;
      for (const auto& pr : prims) {
        d = std::min(d, std::abs(signed_distance(pr.g, pr.X_GR * p_R)));
        out = std::min(out, signed_distance(pr.g, pr.X_GR * (p_R + 1e-3 * n_R)));
      }
      EXPECT_LT(d, 1e-3) << "taxel " << t.id;
      EXPECT_GT(out, 0.5e-3) << "taxel " << t.id << ": normal not outward";
      worst = std::max(worst, d);
      worst_out = std::min(worst_out, out);
    }
    total += layout.num_sensing();
  }
  EXPECT_EQ(total, 2028);
  RecordProperty("taxels", total);
  std::printf("generated iCub skin: %d taxels, max distance to the collision surface %.2g m, "
              "min clearance 1 mm along the normal %.3g m\n", total, worst, worst_out);
}

TEST(skin_icub_generated, ForearmModulesAndPalmRegions) {
  for (const char* f : {"left_forearm.txt", "right_forearm.txt"}) {
    const auto layout = load_skin_layout(skin_dir() / f);
    EXPECT_EQ(layout.representatives().size(), 24u) << f;
    for (const auto& [rep, ids] : layout.representatives()) {
      EXPECT_EQ(rep % 12, 3);
      EXPECT_LT(rep, 24 * 12);
      EXPECT_EQ(ids.size(), 10u);
      for (int id : ids) EXPECT_EQ(id / 12, rep / 12);
    }
    int thermal = 0;
    for (const auto& t : layout.taxels()) thermal += t.thermal;
    EXPECT_EQ(thermal, 0);  // thermal pads are channels without a position
    // Neighbouring taxels of a module are one pitch apart (6.5 mm, as chords on the cylinder).
    const auto& ts = layout.taxels();
    const int c = layout.index_of(3), n0 = layout.index_of(0);
    EXPECT_NEAR((ts[static_cast<size_t>(c)].p_PT - ts[static_cast<size_t>(n0)].p_PT).norm(), 0.0065, 5e-5);
  }
  for (const char* f : {"left_hand.txt", "right_hand.txt"}) {
    const auto layout = load_skin_layout(skin_dir() / f);
    EXPECT_EQ(layout.num_sensing(), 44);
    EXPECT_EQ(layout.representatives().size(), 5u) << f;
    for (int id : {107, 119, 131, 139}) EXPECT_EQ(layout.index_of(id), -1);
    for (const auto& t : layout.taxels()) {
      EXPECT_GE(t.id, 96);
      EXPECT_LT(t.id, 144);
    }
  }
}

}  // namespace
}  // namespace periskin::skin
