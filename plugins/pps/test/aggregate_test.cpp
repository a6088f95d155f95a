// Per-part aggregate of activations (controller input).
#include <gtest/gtest.h>

#include "plugins/pps/aggregate.h"

namespace periskin::pps {
namespace {

TEST(Aggregate, ActivationWeightedPointNormalAndMax) {
  std::vector<TaxelActivation> t = {
      {Vec3(0, 0, 0), Vec3(0, 0, 1), 0.8},
      {Vec3(0.1, 0, 0), Vec3(0, 1, 0), 0.4},
      {Vec3(5, 5, 5), Vec3(1, 0, 0), 0.1},  // below the threshold: ignored
  };
  const auto a = aggregate(t, 0.2);
  ASSERT_TRUE(a.active);
  EXPECT_EQ(a.num_active, 2);
  EXPECT_DOUBLE_EQ(a.max_activation, 0.8);
  EXPECT_NEAR((a.p_L - Vec3(0.1 * 0.4 / 1.2, 0, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((a.n_L - Vec3(0, 0.4, 0.8).normalized()).norm(), 0.0, 1e-15);
  EXPECT_FALSE(aggregate(t, 0.9).active);
  EXPECT_FALSE(aggregate({}).active);
}

}  // namespace
}  // namespace periskin::pps
