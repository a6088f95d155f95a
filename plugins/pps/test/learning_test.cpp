// The learning rule, one-shot learning (Fig 9) and 2D vs distance-only models (Fig S2).
#include <gtest/gtest.h>

#include "plugins/pps/learning_rule.h"

namespace periskin::pps {
namespace {

PpsModel two_taxel_part() {
  PpsModel m;
  m.add_part("l_forearm", {3, 15}, {3, 3, 3, 15, 15, 15, -1});
  m.add_part("r_hand", {101});
  return m;
}

TEST(LearningRule, TouchedGetPositivesOthersOfThePartNegatives) {
  PpsModel m = two_taxel_part();
  PpsLearner L(m);
  for (int k = 0; k < 10; ++k) {
    const double t = 0.05 * k;
    L.observe(0, 0, t, 0.15 - 0.01 * k, 1.5 - 0.1 * k);
    L.observe(0, 1, t, 0.16 - 0.01 * k, 1.6 - 0.1 * k);
    L.observe(1, 0, t, 0.10, 1.0);  // another part: untouched by this contact
  }
  const auto ev = L.on_contact(0, 0.5, {3});
  ASSERT_TRUE(ev.has_value());
  EXPECT_EQ(ev->positive_taxels, std::vector<int>{3});
  EXPECT_EQ(ev->negative_taxels, std::vector<int>{15});
  EXPECT_EQ(ev->positive_samples, 10u);
  EXPECT_EQ(ev->negative_samples, 10u);
  EXPECT_EQ(m.part("l_forearm").taxels[0].histogram.total_positive(), 10u);
  EXPECT_EQ(m.part("l_forearm").taxels[0].histogram.total_negative(), 0u);
  EXPECT_EQ(m.part("l_forearm").taxels[1].histogram.total_negative(), 10u);
  EXPECT_EQ(m.part("r_hand").taxels[0].histogram.total_negative(), 0u);
  EXPECT_TRUE(L.buffer(0, 0).empty());   // cleared after training
  EXPECT_EQ(L.buffer(1, 0).size(), 10u);  // the other part keeps its buffer
}

TEST(LearningRule, WindowCapIdleAndMinimumSamples) {
  PpsModel m = two_taxel_part();
  LearnerParams p;
  p.buffer_window_s = 1.0;
  PpsLearner L(m, p);
  for (int k = 0; k <= 40; ++k) L.observe(0, 0, 0.05 * k, 0.1, 1.0);  // 0 .. 2 s
  EXPECT_EQ(L.buffer(0, 0).size(), 21u);  // samples in [1, 2] s
  auto ev = L.on_contact(0, 2.5, {3});    // window [1.5, 2.5]: 11 samples
  ASSERT_TRUE(ev);
  EXPECT_EQ(ev->positive_samples, 11u);

  LearnerParams o = LearnerParams::original_2014();  // 100 samples, > 20, 2 s idle
  PpsLearner L2(m, o);
  for (int k = 0; k < 150; ++k) L2.observe(0, 1, 0.01 * k, 0.1, 1.0);
  EXPECT_EQ(L2.buffer(0, 1).size(), 100u);
  L2.observe(0, 1, 10.0, 0.1, 1.0);  // after > 2 s of silence: the buffer restarts
  EXPECT_EQ(L2.buffer(0, 1).size(), 1u);
  EXPECT_FALSE(L2.on_contact(0, 10.0, {15}).has_value());  // 1 < 21 samples
}

TEST(LearningRule, SkinContactCriteriaAndMapping) {
  PpsModel m = two_taxel_part();
  PpsLearner L(m);
  L.observe(0, 0, 0.0, 0.05, 0.5);
  L.observe(0, 1, 0.0, 0.05, 0.5);
  EXPECT_FALSE(L.on_skin_contact(0, 0.1, 6.0, {0, 1, 2}));  // pressure <= 7
  EXPECT_FALSE(L.on_skin_contact(0, 0.1, 9.0, {0, 1}));     // 2 taxels, need 3
  EXPECT_FALSE(L.on_skin_contact(0, 0.1, 9.0, {6, 6, 6}));  // no representative
  const auto ev = L.on_skin_contact(0, 0.1, 9.0, {3, 4, 6});
  ASSERT_TRUE(ev);
  EXPECT_EQ(ev->positive_taxels, std::vector<int>{15});
  EXPECT_EQ(ev->negative_taxels, std::vector<int>{3});
}

TEST(LearningRule, SwitchedOffAndReset) {
  PpsModel m = two_taxel_part();
  PpsLearner L(m);
  L.set_learning_enabled(false);
  L.observe(0, 0, 0.0, 0.05, 0.5);
  EXPECT_TRUE(L.buffer(0, 0).empty());
  EXPECT_FALSE(L.on_contact(0, 0.1, {3}));
  L.set_learning_enabled(true);
  L.observe(0, 0, 0.0, 0.05, 0.5);
  ASSERT_TRUE(L.on_contact(0, 0.1, {3}));
  EXPECT_EQ(m.parts()[0].taxels[0].histogram.total_positive(), 1u);
  L.reset();
  EXPECT_EQ(m.parts()[0].taxels[0].histogram.total_positive(), 0u);
}

// A head-on approach at constant speed from 0.22 m to contact, sampled at 50 ms.
void approach(PpsLearner& L, double speed, double t0) {
  GeometryParams g;
  for (double z = 0.22, t = t0; z > 0.0; z -= speed * 0.05, t += 0.05)
    L.observe(0, 0, t, Vec3(0.002, 0, z), Vec3(0, 0, -speed), g);
}

TEST(LearningRule, OnePositiveExampleAlreadyActivatesAlongItsTrajectory) {  // Fig 9
  PpsModel m;
  m.add_part("l_forearm", {3});
  PpsLearner L(m);
  approach(L, 0.08, 0.0);
  ASSERT_TRUE(L.on_contact(0, 2.3, {3}));
  // Along the same trajectory the taxel now fires before contact...
  for (double z = 0.16; z > 0.005; z -= 0.02) {
    const double ttc = z / 0.08;
    EXPECT_GT(m.activation(0, 0, z, ttc), 0.3) << "z=" << z;
  }
  // ... and stays silent for receding or static stimuli.
  EXPECT_EQ(m.activation(0, 0, 0.1, -1.25), 0.0);
}

TEST(LearningRule, ApproachThenRecede2DSilentAtOnce1DUntilItLeavesTheField) {  // Fig S2
  PpsModel m2;
  m2.add_part("p", {0});
  PpsModel m1(RepresentationParams::distance_only());
  m1.add_part("p", {0});
  for (PpsModel* m : {&m2, &m1}) {
    PpsLearner L(*m);
    for (int k = 0; k < 5; ++k) {
      approach(L, 0.06 + 0.01 * k, 10.0 * k);
      ASSERT_TRUE(L.on_contact(0, 10.0 * k + 3.5, {0}));
    }
  }
  // The object comes to 3 cm at 10 cm/s, then goes back out to 0.25 m.
  GeometryParams g;
  bool receding = false;
  int active2_while_receding = 0, active1_inside_field = 0, inside_field_receding = 0;
  double z = 0.18, v = -0.1;
  for (int k = 0; k < 100; ++k) {
    if (z <= 0.03) v = 0.1, receding = true;
    const auto s = distance_ttc(Vec3(0, 0, z), Vec3(0, 0, v), g);
    const double a2 = m2.activation(0, 0, s.d, s.ttc);
    const double a1 = m1.activation(0, 0, s.d, s.ttc);
    if (!receding) {
      EXPECT_GT(a2, 0.05) << "approaching at z=" << z;
      EXPECT_GT(a1, 0.05) << "approaching at z=" << z;
    } else {
      EXPECT_EQ(a2, 0.0) << "2D must be silent while receding, z=" << z;
      if (s.d <= 0.2) {
        ++inside_field_receding;
        if (a1 > 0.05) ++active1_inside_field;
      } else {
        EXPECT_EQ(a1, 0.0) << "1D silent beyond the field, z=" << z;
      }
      if (a2 > 0) ++active2_while_receding;
    }
    z += v * 0.05;
  }
  EXPECT_EQ(active2_while_receding, 0);
  EXPECT_GT(inside_field_receding, 20);
  EXPECT_EQ(active1_inside_field, inside_field_receding);
}

}  // namespace
}  // namespace periskin::pps
