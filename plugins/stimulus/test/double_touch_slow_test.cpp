// double_touch on robots/icub: the right index fingertip reaches taxels on the left forearm
// (within 1 cm, touching it), found by IK over both arms; an unreachable taxel
// is a configuration error.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/bus/msgs/object_event.h"
#include "engine/bus/msgs/stimulus_sources.h"
#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

// Taxels on the left forearm (getH(7) frame: forearm along -y, cylinder r 0.037 around
// (0, y, 0.007)).
const char* kPositions = "[0, -0.04, 0.044, 0, -0.07, 0.044, 0, -0.10, 0.044]";

world::WorldSpec touch_world(const std::string& params, const std::string& name) {
  const std::string text =
      "name: " + name + "\nseed: 2\nrobots:\n  - name: icub\n    urdf: " +
      (source_dir() / "robots/icub/icub.urdf").string() +
      "\n    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 0.7854,"
      " r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854}\n"
      "plugins:\n  - type: double_touch\n    name: touch\n    params: {" + params + "}\n";
  const auto dir = std::filesystem::temp_directory_path() / "periskin_double_touch_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return world::load_world_file(file);
}

TEST(double_touch, FingertipReachesTheTaxelsWithinOneCentimetre) {
  runner::Simulation sim(
      touch_world("positions: " + std::string(kPositions) +
                      ", normals: [0, 0, 1], trials: 3, order: sequential, move_time_s: 1.0,"
                      " approach_distance: 0.04, approach_speed: 0.1, pause_s: 0.1",
                  "touch"),
      "/tmp/periskin_double_touch_test/out");
  auto sources = sim.bus().subscribe<msgs::StimulusSources>("stimulus/touch/sources");
  auto events = sim.bus().subscribe<msgs::ObjectEvent>("stimulus/events");
  const double T = sim.summary()["plugins"]["touch"]["trial_duration_s"].get<double>();
  sim.run(3 * T + 0.05);
  const auto s = sim.summary()["plugins"]["touch"];
  ASSERT_EQ(s["count"].get<int>(), 3) << s.dump(1);
  for (const auto& e : s["ik_error_m"]) EXPECT_LT(e.get<double>(), 1e-3);
  int within = 0;
  for (const auto& t : s["trials"]) {
    EXPECT_TRUE(t["completed"].get<bool>()) << t.dump();
    within += t["min_distance_m"].get<double>() < 0.01;
    EXPECT_TRUE(t["touched"].get<bool>()) << t.dump();
  }
  EXPECT_EQ(within, 3) << s.dump(1);
  // The fingertip is published as a stimulus source every step, with its velocity.
  const auto msgs = sources.take();
  ASSERT_GT(msgs.size(), 100u);
  const auto& src = msgs.back().msg->sources.at(0);
  EXPECT_EQ(src.body, "icub/r_hand_index");
  EXPECT_NEAR(src.radius_m, 0.008, 1e-12);
  const Vec3 tip = sim.world().frame_pose("icub", "r_hand_index_tip") * src.p_FS;
  EXPECT_LT((tip - src.p_W).norm(), 1e-9);
  int starts = 0, ends = 0, touches = 0;
  for (const auto& e : events.take()) {
    starts += e.msg->event == "trial_start";
    ends += e.msg->event == "trial_end";
    touches += e.msg->event == "touch";
  }
  EXPECT_EQ(starts, 3);
  EXPECT_EQ(ends, 3);
  EXPECT_EQ(touches, 3);
}

TEST(double_touch, UnreachableTaxelIsAConfigurationError) {
  try {
    runner::Simulation sim(touch_world("positions: [0, -0.07, 0.044, 0, 0, 1.0], normals: [0, 0, 1]", "far"),
                           "/tmp/periskin_double_touch_test/out");
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("positions"), std::string::npos) << m;
    EXPECT_NE(m.find("taxel 1"), std::string::npos) << m;
    EXPECT_NE(m.find("out of reach"), std::string::npos) << m;
  }
  EXPECT_THROW(runner::Simulation(touch_world("positions: [0, -0.07], normals: [0, 0, 1]", "bad"),
                                  "/tmp/periskin_double_touch_test/out"),
               core::InputError);
  EXPECT_THROW(runner::Simulation(touch_world("positions: [0, -0.07, 0.044], normals: [0, 0, 1],"
                                              " taxel_frame: nowhere", "bad2"),
                                  "/tmp/periskin_double_touch_test/out"),
               core::InputError);
}

}  // namespace
}  // namespace periskin::test
