// ConstantVelocityFilter on synthetic stereo measurements: a point moving at 0.1 m/s measured
// at 30 Hz with 2 mm noise per axis; after 1 s of convergence the filtered velocity is within
// 2 cm/s of the truth at every update, and the position better than the raw measurements.
#include <gtest/gtest.h>

#include <iostream>

#include "engine/core/rng.h"
#include "plugins/vision/constant_velocity_filter.h"

namespace periskin::plugins::vision {
namespace {

TEST(ConstantVelocityFilter, ConvergesToTheVelocityOfAPointMovingAtTenCentimetresPerSecond) {
  ConstantVelocityFilter f;  // defaults: 0.1 m/s^2 acceleration sd, 2 mm measurement sd
  core::RngStream rng(7);
  const Vec3 p0(-0.4, 0.1, 0.3), v(0.02, -0.09, -0.04);  // |v| = 0.1 m/s
  ASSERT_NEAR(v.norm(), 0.1, 0.002);
  double worst_v = 0, raw = 0, filtered = 0;
  int n = 0;
  for (int k = 0; k < 90; ++k) {
    const double t = k / 30.0;
    const Vec3 truth = p0 + t * v;
    const Vec3 z = truth + Vec3(rng.normal(0, 0.002), rng.normal(0, 0.002), rng.normal(0, 0.002));
    f.update(t, z);
    if (t < 1.0) continue;
    worst_v = std::max(worst_v, (f.velocity() - v).norm());
    raw += (z - truth).squaredNorm();
    filtered += (f.position() - truth).squaredNorm();
    ++n;
  }
  std::cout << "worst velocity error after 1 s: " << worst_v * 100 << " cm/s; rms position raw "
            << std::sqrt(raw / n) * 1e3 << " mm, filtered " << std::sqrt(filtered / n) * 1e3 << " mm\n";
  EXPECT_LT(worst_v, 0.02);
  EXPECT_LT(filtered, raw);
  EXPECT_EQ(f.measurements(), 90);
}

TEST(ConstantVelocityFilter, RestartsAfterAGap) {
  ConstantVelocityFilterParams p;
  p.max_gap_s = 0.2;
  ConstantVelocityFilter f(p);
  EXPECT_FALSE(f.initialized());
  f.update(0.0, Vec3(0, 0, 0));
  f.update(0.1, Vec3(0.01, 0, 0));
  EXPECT_EQ(f.measurements(), 2);
  EXPECT_GT(f.velocity().x(), 0.0);
  f.update(0.5, Vec3(1, 1, 1));  // 0.4 s later: a new track
  EXPECT_EQ(f.measurements(), 1);
  EXPECT_EQ(f.position(), Vec3(1, 1, 1));
  EXPECT_EQ(f.velocity(), Vec3::Zero());
  EXPECT_NEAR(f.position_at(0.6).x(), 1.0, 1e-12);
}

}  // namespace
}  // namespace periskin::plugins::vision
