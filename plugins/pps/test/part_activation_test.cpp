// part_activations: frames, RF test, max over stimuli; then aggregate().
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "plugins/pps/aggregate.h"
#include "plugins/pps/learning_rule.h"
#include "plugins/pps/part_activation.h"

namespace periskin::pps {
namespace {

TEST(PartActivation, StimulusInTheLinkFrameReachesTheRightTaxels) {
  PpsModel m;
  m.add_part("l_forearm", {3, 15});
  // Both taxels learn one head-on approach.
  PpsLearner L(m);
  for (int k = 0; k < 40; ++k) {
    const double z = 0.2 - 0.005 * k;
    L.observe(0, 0, 0.05 * k, z, z / 0.1);
    L.observe(0, 1, 0.05 * k, z, z / 0.1);
  }
  ASSERT_TRUE(L.on_contact(0, 2.0, {3, 15}));
  // Taxel 3 at the origin facing +z; taxel 15 at x = 0.3 m facing +x.
  const std::vector<Pose> X_LT = {make_pose(Vec3::Zero()),
                                  make_pose(Vec3(0.3, 0, 0), taxel_frame_from_normal(Vec3(1, 0, 0)))};
  // A stimulus 8 cm above taxel 3 moving down at 10 cm/s, and one receding from taxel 15.
  const std::vector<Stimulus> stimuli = {{Vec3(0, 0, 0.08), Vec3(0, 0, -0.1)},
                                         {Vec3(0.38, 0, 0), Vec3(0.1, 0, 0)}};
  std::vector<double> a;
  std::vector<std::optional<DistanceTtc>> s;
  part_activations(m, 0, X_LT, stimuli, GeometryParams{}, a, &s);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_GT(a[0], 0.5);
  EXPECT_NEAR(s[0]->d, 0.08, 1e-12);
  EXPECT_NEAR(s[0]->ttc, 0.8, 1e-12);
  EXPECT_EQ(a[1], 0.0);  // receding: silent (but inside its RF)
  ASSERT_TRUE(s[1].has_value());
  EXPECT_LT(s[1]->ttc, 0.0);

  std::vector<TaxelActivation> ta = {{X_LT[0].translation(), Vec3::UnitZ(), a[0]},
                                     {X_LT[1].translation(), Vec3::UnitX(), a[1]}};
  const auto agg = aggregate(ta);
  ASSERT_TRUE(agg.active);
  EXPECT_NEAR((agg.p_L - Vec3::Zero()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((agg.n_L - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_THROW(part_activations(m, 0, {X_LT[0]}, stimuli, GeometryParams{}, a), core::Error);
}

}  // namespace
}  // namespace periskin::pps
