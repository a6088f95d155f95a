// D and TTC (paper eqs. 1-2), conventions, receptive fields, taxel frames.
#include <gtest/gtest.h>

#include <cmath>

#include "plugins/pps/stimulus_geometry.h"

namespace periskin::pps {
namespace {

TEST(Geometry, Eq1Eq2HeadOnApproach) {
  // 10 cm above the taxel, moving toward it at 5 cm/s: D = 0.1 m, TTC = 2 s.
  const auto s = distance_ttc(Vec3(0, 0, 0.1), Vec3(0, 0, -0.05));
  EXPECT_DOUBLE_EQ(s.d, 0.1);
  EXPECT_DOUBLE_EQ(s.ttc, 2.0);
  // Receding: TTC < 0. Behind the skin: D < 0.
  EXPECT_LT(distance_ttc(Vec3(0, 0, 0.1), Vec3(0, 0, 0.05)).ttc, 0.0);
  EXPECT_DOUBLE_EQ(distance_ttc(Vec3(0, 0, -0.03), Vec3(0, 0, 0.05)).d, -0.03);
  // Static: TTC = +inf (silent in 2D).
  EXPECT_TRUE(std::isinf(distance_ttc(Vec3(0, 0, 0.1), Vec3::Zero()).ttc));
}

TEST(Geometry, Eq2UsesTheVelocityProjectedOnD) {
  // d = (0.03, 0, 0.04), |d| = 0.05; v = (0, 0.1, -0.05): v_d = (v.d)/|d| = -0.04 m/s.
  const Vec3 d(0.03, 0, 0.04), v(0, 0.1, -0.05);
  const auto s = distance_ttc(d, v);
  EXPECT_NEAR(s.d, 0.05, 1e-15);
  EXPECT_NEAR(s.ttc, 0.05 / 0.04, 1e-12);  // -sgn(d.v) |d| / |v_d|
}

TEST(Geometry, AlongTrajectoryConventionOfTheMonteCarlo) {
  GeometryParams g;
  g.convention = DistanceConvention::kAlongTrajectory;
  // 45 deg descent from z = 0.1: path length to the plane 0.1 sqrt(2), TTC = z / |v_z|.
  const double c = std::sqrt(0.5);
  const auto s = distance_ttc(Vec3(0.05, 0, 0.1), Vec3(-0.1 * c, 0, -0.1 * c), g);
  EXPECT_NEAR(s.d, 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s.ttc, 0.1 / (0.1 * c), 1e-12);
}

TEST(Geometry, RadiusShiftAndDistanceOffset) {
  GeometryParams g;
  g.stimulus_radius_m = 0.05;
  EXPECT_NEAR(distance_ttc(Vec3(0, 0, 0.15), Vec3(0, 0, -0.1), g).d, 0.10, 1e-15);
  g.stimulus_radius_m = -1;
  g.distance_offset_m = -0.1;
  const auto s = distance_ttc(Vec3(0, 0, 0.15), Vec3(0, 0, -0.1), g);
  EXPECT_NEAR(s.d, 0.05, 1e-15);
  EXPECT_NEAR(s.ttc, 1.5, 1e-12);
}

TEST(Geometry, ReceptiveFieldShapes) {
  GeometryParams g;  // 2014 cone, 50 deg, near-skin cylinder 0.089 m up to 0.075 m
  EXPECT_TRUE(inside_receptive_field(Vec3(0, 0, 0.15), g));
  EXPECT_TRUE(inside_receptive_field(Vec3(0.1, 0, 0.1), g));     // 45 deg < 50
  EXPECT_FALSE(inside_receptive_field(Vec3(0.12, 0, 0.08), g));  // 56 deg
  EXPECT_TRUE(inside_receptive_field(Vec3(0.08, 0, 0.01), g));   // near-skin cylinder
  EXPECT_FALSE(inside_receptive_field(Vec3(0, 0, 0.21), g));     // beyond 0.2 m
  EXPECT_TRUE(inside_receptive_field(Vec3(0, 0, -0.05), g));     // mirrored, D = -0.05
  EXPECT_FALSE(inside_receptive_field(Vec3(0, 0, -0.11), g));
  g.rf.shape = ReceptiveFieldShape::kSectorHead;
  EXPECT_TRUE(inside_receptive_field(Vec3(0.069, 0.069, 0.0), g));  // 7 cm square at the skin
  EXPECT_FALSE(inside_receptive_field(Vec3(0.071, 0, 0.0), g));
  EXPECT_TRUE(inside_receptive_field(Vec3(0.15, 0, 0.1), g));
  g.rf.shape = ReceptiveFieldShape::kNone;
  EXPECT_TRUE(inside_receptive_field(Vec3(0.19, 0, 0.0), g));
  EXPECT_FALSE(stimulus_sample(Vec3(0, 0, NAN), Vec3::Zero(), g).has_value());
}

TEST(Geometry, OriginalTaxelFrameIsRightHandedWithZAlongTheNormal) {
  for (const Vec3& n : {Vec3(0, 0, 1), Vec3(-0.9877, 0.0707, 0.1393), Vec3(0, 1, 0), Vec3(1, 0, 0)}) {
    const Mat3 R = taxel_frame_from_normal(n);
    EXPECT_NEAR((R.transpose() * R - Mat3::Identity()).norm(), 0.0, 1e-6);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-6);
    EXPECT_NEAR((R.col(2) - n.normalized()).norm(), 0.0, 1e-12);
  }
  // Velocities are rotated, not translated.
  const Pose X_LT = make_pose(Vec3(1, 2, 3), taxel_frame_from_normal(Vec3(0, 0, 1)));
  EXPECT_NEAR((velocity_in_taxel(X_LT, Vec3(0, 0, -1)) - Vec3(0, 0, -1)).norm(), 0.0, 1e-7);
  EXPECT_NEAR((position_in_taxel(X_LT, Vec3(1, 2, 3.1)) - Vec3(0, 0, 0.1)).norm(), 0.0, 1e-7);
}

}  // namespace
}  // namespace periskin::pps
