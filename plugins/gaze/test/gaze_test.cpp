// gaze with object_tracker on robots/icub: a pink ball moving across the view at 0.1 m/s,
// starting off-centre, is brought to and kept near the centre of both eye images (within
// 10 px after 1 s); the neck and eyes turn and the cameras follow them; bad joint names are
// located errors.
#include <gtest/gtest.h>

#include <iostream>

#include "engine/bus/msgs/image.h"
#include "engine/bus/msgs/visual_markers.h"
#include "engine/core/error.h"
#include "engine/robot/sim_robot.h"
#include "engine/runner/simulation.h"
#include "tests/support/icub_ball_world.h"

namespace periskin::test {
namespace {

const std::filesystem::path kOut = "/tmp/periskin_gaze_test";

world::WorldSpec gaze_world(const Vec3& p_W, const Vec3& v_W, const std::string& gaze_params) {
  world::WorldSpec w = icub_ball_world(p_W, v_W, {0.9, 0.4, 0.7, 1}, 0.02, "object_tracker", "{}");
  world::PluginSpec g;
  g.type = g.name = "gaze";
  g.params = YAML::Load(gaze_params);
  w.plugins.push_back(g);
  return w;
}

TEST(Gaze, KeepsAMovingObjectNearTheImageCentres) {
  Pose X_WC;
  Vec3 centre;
  {
    runner::Simulation probe(gaze_world(Vec3(2, 0, 0), Vec3::Zero(), "{}"), kOut);
    X_WC = probe.world().frame_pose("icub", "l_eye");
    centre = 0.5 * (X_WC.translation() + probe.world().frame_pose("icub", "r_eye").translation());
  }
  const Mat3 R = X_WC.linear();
  // 0.45 m ahead, 0.1 m to the left of the image and 0.05 m below: (-64, +29) px off-centre.
  const Vec3 start = centre + R * Vec3(-0.1, 0.05, 0.45);
  const Vec3 v_W = R * Vec3(1, -0.3, 0).normalized() * 0.1;
  runner::Simulation sim(gaze_world(start, v_W, "{}"), kOut);
  auto markers = sim.bus().subscribe<msgs::VisualMarkers>("vision/object_tracker/markers");
  auto images = sim.bus().subscribe<msgs::Image>("camera/left/image");
  const auto& icub = sim.world().robot("icub");
  const Eigen::VectorXd q0 = icub.joint_positions();
  double worst = 0, first_t = -1;
  int converged = 0;
  for (int k = 0; k < 2000; ++k) {
    sim.step();
    for (const auto& e : markers.take()) {
      const msgs::VisualMarker& m = e->markers.at(0);
      if (!m.triangulated) continue;
      if (first_t < 0) first_t = e->t;
      if (e->t - first_t < 1.0) continue;
      worst = std::max({worst, std::abs(m.u_left - 160), std::abs(m.v_left - 120), std::abs(m.u_right - 160),
                        std::abs(m.v_right - 120)});
      ++converged;
    }
    // The camera follows the eye link.
    for (const auto& img : images.take()) {
      const Pose X = sim.world().frame_pose("icub", "l_eye");
      EXPECT_LT((img->p_WC - X.translation()).norm(), 1e-9);
    }
  }
  const Eigen::VectorXd dq = icub.joint_positions() - q0;
  const auto& kin = icub.kinematics();
  const double neck_yaw = dq[kin.dof_index("neck_yaw")], pan = dq[kin.dof_index("l_eye_pan_joint")];
  std::cout << "gaze: tracked from t = " << first_t << " s; after 1 s the worst offset from the centre is " << worst
            << " px over " << converged << " pairs; neck_yaw moved " << neck_yaw << " rad, l_eye_pan " << pan
            << " rad; summary " << sim.summary()["plugins"]["gaze"].dump() << "\n";
  EXPECT_GE(first_t, 0.0);
  EXPECT_GT(converged, 25);
  EXPECT_LT(worst, 10.0);
  EXPECT_GT(std::abs(neck_yaw), 0.05);  // the head turned to follow
}

TEST(Gaze, UnknownJointIsALocatedError) {
  try {
    runner::Simulation sim(gaze_world(Vec3(2, 0, 0), Vec3::Zero(), "{neck_joints: [neck_spin]}"), kOut);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("neck_spin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("neck_joints"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace periskin::test
