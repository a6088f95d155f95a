// object_tracker on rendered iCub eye images, and marker_tracker's triangulation over the
// working range:
// - a marker at 24 known positions 0.25-0.6 m from the eyes is triangulated within 1 cm
//   (the distribution is printed: mean, p95, max);
// - a pink ball moving across the view at 0.1 m/s is detected by its motion, tracked by
//   CamShift in both eyes, and its Kalman-filtered velocity in the robot root frame is within
//   2 cm/s of the truth after 1 s;
// - a looming ball (approaching the eyes from 0.6 m) stays tracked, within 1 cm;
// - both trackers publish the filtered target as msgs::StimulusSources (p_W, v_W).
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/bus/msgs/visual_markers.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "tests/support/icub_ball_world.h"

namespace periskin::test {
namespace {

const std::filesystem::path kOut = "/tmp/periskin_object_tracker_test";

struct Eyes {
  Vec3 centre;   // midpoint of the optical centres
  Pose X_WC;     // left optical frame
};

Eyes eyes() {
  runner::Simulation probe(icub_ball_world(Vec3(2, 0, 0), Vec3::Zero(), {1, 0, 0, 1}, 0.01, "marker_tracker", "{}"), kOut);
  const Pose l = probe.world().frame_pose("icub", "l_eye"), r = probe.world().frame_pose("icub", "r_eye");
  return {0.5 * (l.translation() + r.translation()), l};
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::ceil(q * v.size()) - 1))];
}

TEST(StereoTriangulation, MarkerFrom25To60CentimetresWithinOneCentimetre) {
  const Eyes e = eyes();
  // Camera every step: one stereo pair per position.
  runner::Simulation sim(icub_ball_world(Vec3(2, 0, 0), Vec3::Zero(), {0.9, 0.1, 0.1, 1}, 0.01, "marker_tracker",
                                    "{name: ball}", 1000.0),
                         kOut);
  auto markers = sim.bus().subscribe<msgs::VisualMarkers>("vision/marker_tracker/markers");
  const auto ball = *sim.world().find("ball");
  const Mat3 R = e.X_WC.linear();  // optical frame: +z forward, +x right, +y down
  std::vector<double> err;
  const double dirs[3][2] = {{0, 0}, {8, -5}, {-8, 5}};  // azimuth, elevation (deg) about the axis
  for (int i = 0; i < 8; ++i) {
    const double d = 0.25 + 0.05 * i;
    for (const auto& a : dirs) {
      const double az = a[0] * M_PI / 180, el = a[1] * M_PI / 180;
      const Vec3 dir_C(std::sin(az) * std::cos(el), -std::sin(el), std::cos(az) * std::cos(el));
      const Vec3 p = e.centre + d * (R * dir_C);
      sim.world().set_pose(ball, make_pose(p));
      sim.step();
      const auto all = markers.take();
      ASSERT_EQ(all.size(), 1u);
      const msgs::VisualMarker& m = all[0].msg->markers.at(0);
      ASSERT_TRUE(m.triangulated) << "d = " << d << " az " << a[0];
      err.push_back((m.p_W - sim.world().pose(ball).translation()).norm());
    }
  }
  double mean = 0;
  for (double x : err) mean += x / err.size();
  const double mx = *std::max_element(err.begin(), err.end());
  std::cout << "stereo triangulation, 24 positions 0.25-0.6 m: mean " << mean * 1e3 << " mm, p95 "
            << percentile(err, 0.95) * 1e3 << " mm, max " << mx * 1e3 << " mm\n";
  EXPECT_LT(mx, 0.01);
}

// Start 0.4 m in front of the eyes, 0.1 m to one side, moving across at 0.1 m/s (with a
// small component toward the robot).
TEST(ObjectTracker, KalmanVelocityOfAnObjectMovingAtTenCentimetresPerSecond) {
  const Eyes e = eyes();
  const Mat3 R = e.X_WC.linear();
  const Vec3 start = e.centre + R * Vec3(-0.1, 0.02, 0.4);
  const Vec3 v_W = R * Vec3(0.098, 0, -0.02).normalized() * 0.1;
  runner::Simulation sim(icub_ball_world(start, v_W, {0.9, 0.4, 0.7, 1}, 0.02, "object_tracker", "{}"), kOut);
  auto markers = sim.bus().subscribe<msgs::VisualMarkers>("vision/object_tracker/markers");
  auto sources = sim.bus().subscribe<msgs::StimulusSources>("vision/object_tracker/sources");
  const auto ball = *sim.world().find("ball");
  const Mat3 R_RW = sim.world().robot("icub").root_pose().linear().transpose();
  double worst_v = 0, worst_p = 0;
  int converged = 0, pairs = 0;
  double first_filtered_t = -1;
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    for (const auto& m : markers.take()) {
      const msgs::VisualMarker& o = m.msg->markers.at(0);
      ++pairs;
      if (!o.filtered) continue;
      if (first_filtered_t < 0) first_filtered_t = m.msg->t;
      const Vec3 truth = sim.world().pose(ball).translation();
      if (o.triangulated) worst_p = std::max(worst_p, (o.p_W - truth).norm());
      if (m.msg->t - first_filtered_t < 1.0) continue;
      EXPECT_TRUE(o.triangulated) << "t = " << m.msg->t;
      worst_v = std::max(worst_v, (o.v_R - R_RW * v_W).norm());
      EXPECT_LT((o.v_W - v_W).norm(), 0.02 + 1e-12);
      ++converged;
    }
    for (const auto& s : sources.take()) {
      if (s->sources.empty()) continue;
      EXPECT_EQ(s->sources[0].name, "object");
      EXPECT_NEAR(s->sources[0].radius_m, 0.02, 0.004);  // from the blob area and depth
    }
  }
  std::cout << "moving object: first filtered at t = " << first_filtered_t << " s, worst velocity error after 1 s "
            << worst_v * 100 << " cm/s over " << converged << " of " << pairs << " pairs, worst triangulation "
            << worst_p * 1e3 << " mm\n";
  EXPECT_GE(first_filtered_t, 0.0);
  EXPECT_LT(first_filtered_t, 0.2);  // detected from the second or third pair's motion
  EXPECT_GT(converged, 20);
  EXPECT_LT(worst_v, 0.02);
  EXPECT_LT(worst_p, 0.01);
}

// A ball looming toward the eyes from 0.6 m at 0.15 m/s: tracked all the way to 0.3 m.
TEST(ObjectTracker, FollowsALoomingObject) {
  const Eyes e = eyes();
  const Mat3 R = e.X_WC.linear();
  const Vec3 start = e.centre + R * Vec3(0.03, 0.03, 0.6);
  const Vec3 v_W = R * Vec3(-0.03, -0.03, -0.3).normalized() * 0.15;
  runner::Simulation sim(icub_ball_world(start, v_W, {0.2, 0.8, 0.3, 1}, 0.02, "object_tracker", "{name: looming}"), kOut);
  auto markers = sim.bus().subscribe<msgs::VisualMarkers>("vision/object_tracker/markers");
  const auto ball = *sim.world().find("ball");
  int tracked = 0, pairs = 0;
  double worst = 0;
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    for (const auto& m : markers.take()) {
      const msgs::VisualMarker& o = m.msg->markers.at(0);
      ++pairs;
      if (m.msg->t < 0.2) continue;  // detection needs two images
      EXPECT_TRUE(o.triangulated) << "t = " << m.msg->t;
      if (!o.triangulated) continue;
      ++tracked;
      worst = std::max(worst, (o.p_W - sim.world().pose(ball).translation()).norm());
    }
  }
  std::cout << "looming object: tracked " << tracked << " of " << pairs << " pairs, worst error " << worst * 1e3
            << " mm\n";
  EXPECT_GT(tracked, 50);
  EXPECT_LT(worst, 0.01);
}

TEST(ObjectTracker, StillSceneStartsNoTrack) {
  runner::Simulation sim(icub_ball_world(eyes().centre + Vec3(-0.4, 0, 0), Vec3::Zero(), {0.9, 0.4, 0.7, 1}, 0.02,
                                    "object_tracker", "{}"),
                         kOut);
  auto sources = sim.bus().subscribe<msgs::StimulusSources>("vision/object_tracker/sources");
  for (int k = 0; k < 300; ++k) sim.step();
  const auto all = sources.take();
  EXPECT_EQ(all.size(), 9u);
  for (const auto& s : all) EXPECT_TRUE(s->sources.empty());
}

}  // namespace
}  // namespace periskin::test
