// marker_tracker on rendered iCub eye images: a red ball moving at 0.1 m/s in front of the
// eyes is triangulated within 1 cm at every stereo pair; the estimate in the root frame
// agrees with the world estimate; a marker out of view is reported as not seen.
#include <gtest/gtest.h>

#include "engine/bus/msgs/visual_markers.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "tests/support/icub_ball_world.h"

namespace periskin::test {
namespace {

world::WorldSpec world_with_ball(const Vec3& p_W, const Vec3& v_W) {
  return icub_ball_world(p_W, v_W, {0.9, 0.1, 0.1, 1}, 0.012, "marker_tracker", "{name: ball}");
}

TEST(MarkerTracker, TriangulatesAMovingBallWithinOneCentimetre) {
  // Start 0.35 m in front of the eyes (-x of the root), slightly to the robot's right,
  // moving right to left at 0.1 m/s.
  runner::Simulation probe(world_with_ball(Vec3::Zero(), Vec3::Zero()), "/tmp/periskin_vision_test");
  const Vec3 eyes = 0.5 * (probe.world().frame_pose("icub", "l_eye").translation() +
                           probe.world().frame_pose("icub", "r_eye").translation());
  const Vec3 start = eyes + Vec3(-0.35, 0.05, -0.08);
  runner::Simulation sim(world_with_ball(start, Vec3(0, -0.1, 0)), "/tmp/periskin_vision_test");
  auto markers = sim.bus().subscribe<msgs::VisualMarkers>("vision/marker_tracker/markers");
  const auto ball = *sim.world().find("ball");
  double worst = 0;
  int seen = 0;
  for (int k = 0; k < 500; ++k) {
    sim.step();
    for (const auto& e : markers.take()) {
      const msgs::VisualMarker& m = e.msg->markers.at(0);
      EXPECT_EQ(m.name, "ball");
      ASSERT_TRUE(m.triangulated) << "step " << k;
      const Vec3 truth = sim.world().pose(ball).translation();  // same step as the images
      worst = std::max(worst, (m.p_W - truth).norm());
      const Vec3 p_R = sim.world().robot("icub").root_pose().inverse() * m.p_W;
      EXPECT_LT((p_R - m.p_R).norm(), 1e-9);
      EXPECT_LT(m.ray_gap_m, 0.005);
      ++seen;
    }
  }
  EXPECT_EQ(seen, 15);  // 30 Hz over 0.5 s
  EXPECT_LT(worst, 0.01);
  std::cout << "moving ball: worst triangulation error " << worst * 1e3 << " mm over " << seen
            << " stereo pairs\n";
}

TEST(MarkerTracker, MarkerOutOfViewIsNotTriangulated) {
  runner::Simulation sim(world_with_ball(Vec3(2.0, 0, 0), Vec3::Zero()), "/tmp/periskin_vision_test");
  auto markers = sim.bus().subscribe<msgs::VisualMarkers>("vision/marker_tracker/markers");
  sim.step();
  const auto all = markers.take();
  ASSERT_EQ(all.size(), 1u);
  EXPECT_FALSE(all[0].msg->markers[0].visible_left);
  EXPECT_FALSE(all[0].msg->markers[0].triangulated);
}

}  // namespace
}  // namespace periskin::test
