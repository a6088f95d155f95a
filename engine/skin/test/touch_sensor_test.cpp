// Touch: contact points to per-taxel pressure (0..255) and clustered contact events.
#include "engine/skin/touch_sensor.h"

#include <gtest/gtest.h>

namespace periskin::skin {
namespace {

constexpr double kPitch = 0.0065;

// A 10 x 10 grid of taxels at iCub's pitch on the plane z = 0 of P, normals +z.
SkinLayout grid() {
  std::vector<Taxel> t;
  for (int i = 0; i < 100; ++i) {
    Taxel x;
    x.id = i;
    x.p_PT = Vec3((i % 10) * kPitch, (i / 10) * kPitch, 0);
    t.push_back(x);
  }
  return SkinLayout("grid", "", 100, t);
}

TEST(skin_touch, PressureUnderTheContactOnlyAndOneEventAtItsCentre) {
  const auto layout = grid();
  TouchSensor touch(layout, {});
  const Pose X_WP = make_pose(Vec3(1, 2, 3), rotation_from_rpy(Vec3(0.2, 0.1, -0.4)));
  const Vec3 c_P(4.3 * kPitch, 5.6 * kPitch, 0.0);
  TouchResult out;
  touch.sense(X_WP, {{X_WP * c_P, 1.0, 5}}, nullptr, out);
  ASSERT_EQ(out.pressure.size(), 100u);
  int pressed = 0;
  for (const auto& t : layout.taxels()) {
    const double d = (t.p_PT - c_P).norm();
    if (d >= touch.options().contact_radius) {
      EXPECT_EQ(out.pressure[static_cast<size_t>(t.id)], 0.0) << t.id;
    } else {
      EXPECT_NEAR(out.pressure[static_cast<size_t>(t.id)], std::round(50.0 * (1 - d / 0.01)), 1e-9);
      pressed += out.pressure[static_cast<size_t>(t.id)] > 0;
    }
  }
  EXPECT_GE(pressed, 3);
  ASSERT_EQ(out.events.size(), 1u);
  const auto& e = out.events[0];
  EXPECT_LT((e.cop_P - c_P).norm(), kPitch);
  EXPECT_LT((e.cop_W - X_WP * c_P).norm(), kPitch);
  EXPECT_LT((e.normal_W - X_WP.linear() * Vec3::UnitZ()).norm(), 1e-12);
  EXPECT_NEAR(e.force, 1.0, 1e-12);
  EXPECT_EQ(e.other_bodies, std::vector<int>{5});
}

TEST(skin_touch, TwoDistantContactsGiveTwoEvents) {
  const auto layout = grid();
  TouchSensor touch(layout, {});
  TouchResult out;
  touch.sense(Pose::Identity(), {{Vec3(0.5 * kPitch, 0.5 * kPitch, 0), 1.0, 1}, {Vec3(8 * kPitch, 8 * kPitch, 0), 2.0, 2}},
              nullptr, out);
  ASSERT_EQ(out.events.size(), 2u);
  EXPECT_EQ(out.events[0].other_bodies, std::vector<int>{1});
  EXPECT_NEAR(out.events[1].force, 2.0, 1e-12);
}

TEST(skin_touch, DeadTaxelsAndSaturation) {
  const auto layout = grid();
  TouchOptions o;
  o.dead = {44};
  TouchSensor touch(layout, o);
  TouchResult out;
  touch.sense(Pose::Identity(), {{Vec3(4 * kPitch, 4 * kPitch, 0), 100.0, 1}}, nullptr, out);
  EXPECT_EQ(out.pressure[44], 0.0);
  EXPECT_EQ(out.pressure[45], 255.0);
}

TEST(skin_touch, NoiseIsSeededAndClamped) {
  const auto layout = grid();
  TouchOptions o;
  o.noise_sd = 2.0;
  TouchSensor touch(layout, o);
  TouchResult a, b;
  core::RngStream r1(3, "noise"), r2(3, "noise");
  touch.sense(Pose::Identity(), {}, &r1, a);
  touch.sense(Pose::Identity(), {}, &r2, b);
  EXPECT_EQ(a.pressure, b.pressure);
  double sum = 0;
  for (double v : a.pressure) {
    EXPECT_GE(v, 0.0);
    sum += v;
  }
  EXPECT_GT(sum, 0.0);
  EXPECT_TRUE(a.events.empty());  // noise stays under the threshold 7 (3.5 sd)
}

}  // namespace
}  // namespace periskin::skin

#include "tests/support/test_paths.h"

namespace periskin::skin {
namespace {

// Pressing onto iCub's left forearm skin (official V2 layout): at every taxel in turn, a
// contact point 1 mm inside the cover raises pressure only within the contact radius and
// gives one contact event centred within one taxel pitch of the press.
TEST(skin_touch, PressOnTheIcubForearmLayout) {
  PERISKIN_REQUIRE_SHARED();
  const auto layout =
      load_skin_layout(test::shared_dir() / "reference/icub-skin/positions/left_forearm_V2.txt");
  TouchSensor touch(layout, {});
  TouchResult out;
  int presses = 0;
  for (const auto& t : layout.taxels()) {
    const Vec3 c = t.p_PT - 0.001 * t.n_P;
    touch.sense(Pose::Identity(), {{c, 1.0, 9}}, nullptr, out);
    for (const auto& u : layout.taxels()) {
      if ((u.p_PT - c).norm() >= touch.options().contact_radius) {
        ASSERT_EQ(out.pressure[static_cast<size_t>(u.id)], 0.0) << "press at " << t.id << ", taxel " << u.id;
      }
    }
    EXPECT_GT(out.pressure[static_cast<size_t>(t.id)], 7.0);
    ASSERT_EQ(out.events.size(), 1u) << t.id;
    EXPECT_LT((out.events[0].cop_P - t.p_PT).norm(), kPitch) << t.id;
    EXPECT_GT(out.events[0].normal_P.dot(t.n_P), 0.9);
    ++presses;
  }
  EXPECT_EQ(presses, 240);
}

}  // namespace
}  // namespace periskin::skin
