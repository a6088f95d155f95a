// looming on robots/icub without skin: objects land at the target at the requested speed
// and the approach records (minimum distance, contact from physics contacts) are right.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/bus/msgs/object_event.h"
#include "engine/core/error.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

const Vec3 kTarget_F(0, -0.07, -0.03);  // on the left forearm, facing up at home (getH(7) -z side)

world::WorldSpec looming_world(const std::string& params, const std::string& name) {
  const std::string text =
      "name: " + name + "\nseed: 5\nrobots:\n  - name: icub\n    urdf: " +
      (source_dir() / "robots/icub/icub.urdf").string() +
      "\n    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 0.7854,"
      " r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854}\n"
      "plugins:\n  - type: looming\n    name: loom\n    params: {frame: l_forearm_dh_frame, "
      "target: [0, -0.07, -0.03], normal: [0, 0, -1], body_part: left_forearm, start_delay_s: 0.1, "
      "pause_s: 0.2, hold_s: 0.2, " + params + "}\n";
  const auto dir = std::filesystem::temp_directory_path() / "periskin_looming_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / (name + ".yaml");
  std::ofstream(file) << text;
  return world::load_world_file(file);
}

struct LoomingRun {
  nlohmann::json summary;
  std::vector<msgs::ObjectEvent> events;
  Vec3 target_W;
};

LoomingRun run_looming(const std::string& params, const std::string& name, double duration) {
  runner::Simulation sim(looming_world(params, name), "/tmp/periskin_looming_test/out");
  auto events = sim.bus().subscribe<msgs::ObjectEvent>("stimulus/events");
  LoomingRun r;
  r.target_W = sim.world().frame_pose("icub", "l_forearm_dh_frame") * kTarget_F;
  sim.run(duration);
  sim.finish();
  for (const auto& e : events.take()) r.events.push_back(*e.msg);
  r.summary = sim.summary()["plugins"]["loom"];
  return r;
}

TEST(looming, ObjectsLandOnTheTargetAtTheRequestedSpeedAndTouch) {
  const LoomingRun r = run_looming("count: 3, speed: [0.2, 0.3], start_distance: [0.25, 0.3], shapes: [sphere, box, cylinder],"
                    " size: [0.02, 0.03], landing_radius: 0.01, motion: approach_retreat",
                    "land", 7.5);
  const auto& list = r.summary["approaches"];
  ASSERT_EQ(list.size(), 3u) << r.summary.dump(1);
  for (const auto& a : list) {
    EXPECT_EQ(a["body_part"], "left_forearm");
    EXPECT_TRUE(a["completed"].get<bool>()) << a.dump();
    EXPECT_TRUE(a["contact"].get<bool>()) << a.dump();
    EXPECT_LT(a["min_distance_m"].get<double>(), 1e-3) << a.dump();
    const double v = a["speed_mps"], vm = a["measured_speed_mps"];
    EXPECT_GE(v, 0.2);
    EXPECT_LE(v, 0.3);
    EXPECT_NEAR(vm, v, 0.01 * v) << a.dump();
    EXPECT_LE(a["landing_offset_m"].get<double>(), 0.01);
  }
  // "landed" where the surface meets the target zone: the centre within the object's
  // extent (<= 0.03 * sqrt(3) for a box) + landing radius of the target.
  int landed = 0, spawned = 0, removed = 0;
  for (const auto& e : r.events) {
    if (e.event == "landed") {
      ++landed;
      EXPECT_LT((e.p_W - r.target_W).norm(), 0.03 * std::sqrt(3.0) + 0.01 + 1e-3);
    }
    spawned += e.event == "spawned";
    removed += e.event == "removed";
  }
  EXPECT_EQ(landed, 3);
  EXPECT_EQ(spawned, 3);
  EXPECT_EQ(removed, 3);
}

// A near miss: the object stops 5 cm short of the target; no contact, min distance 5 cm.
TEST(looming, NearMissIsRecordedWithItsDistanceAndNoContact) {
  const LoomingRun r = run_looming("count: 1, speed: [0.25, 0.25], start_distance: [0.3, 0.3], landing_radius: 0,"
                    " cone_half_angle_deg: 0, stop_distance: 0.05, motion: approach", "miss", 1.8);
  const auto& a = r.summary["approaches"].at(0);
  EXPECT_FALSE(a["contact"].get<bool>()) << a.dump();
  EXPECT_FALSE(a["robot_contact"].get<bool>()) << a.dump();
  EXPECT_NEAR(a["min_distance_m"].get<double>(), 0.05, 1.5e-3) << a.dump();
  EXPECT_NEAR(a["min_target_distance_m"].get<double>(), 0.05, 1.5e-3) << a.dump();
  EXPECT_TRUE(a["completed"].get<bool>()) << a.dump();
}

TEST(looming, SameSeedSameApproaches) {
  const std::string p = "count: 1, speed: [0.1, 0.3], start_distance: [0.2, 0.3], shapes: [box, capsule]";
  const LoomingRun a = run_looming(p, "seed_a", 1.5), b = run_looming(p, "seed_b", 1.5);
  EXPECT_EQ(a.summary["approaches"].dump(), b.summary["approaches"].dump());
}

// Several body parts in one instance, presented in turn: the left forearm and the right palm.
TEST(looming, TargetsArePresentedInTurn) {
  world::WorldSpec spec = looming_world("count: 2, speed: [0.25, 0.3], start_distance: [0.2, 0.25]", "turns");
  spec.plugins[0].params.remove("frame");
  spec.plugins[0].params.remove("target");
  spec.plugins[0].params.remove("normal");
  spec.plugins[0].params.remove("body_part");
  spec.plugins[0].params["targets"] = YAML::Load(
      "{left_forearm: {frame: l_forearm_dh_frame, target: [0, -0.07, -0.03], normal: [0, 0, -1]},"
      " right_palm: {frame: r_hand_dh_frame, target: [-0.025, 0, 0], normal: [0, 0, 1]}}");
  runner::Simulation sim(std::move(spec), "/tmp/periskin_looming_test/out");
  sim.run(4.0);
  const auto list = sim.summary()["plugins"]["loom"]["approaches"];
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0]["body_part"], "left_forearm");
  EXPECT_EQ(list[1]["body_part"], "right_palm");
  for (const auto& a : list) {
    EXPECT_TRUE(a["contact"].get<bool>()) << a.dump();
    EXPECT_TRUE(a["completed"].get<bool>()) << a.dump();
  }
}

TEST(looming, BadParametersAreNamed) {
  for (const auto& [params, field] : std::vector<std::pair<std::string, std::string>>{
           {"frame: no_frame", "frame"}, {"speed: [-0.1, 0.2]", "speed"},
           {"speed: [0.3, 0.2]", "speed"}, {"shapes: [octopus]", "shapes"},
           {"robot: nao", "robot"}, {"normal: [0, 0, 0]", "normal"},
           {"targets: {a: {frame: l_hand_dh_frame}}", "frame"},
           {"targets: {a: {frame: nowhere}}", "frame"}}) {
    world::WorldSpec spec = looming_world("count: 1", "bad");
    const YAML::Node override_node = YAML::Load("{" + params + "}");
    for (const auto& kv : override_node) spec.plugins[0].params[kv.first.Scalar()] = kv.second;
    try {
      runner::Simulation sim(std::move(spec), "/tmp/periskin_looming_test/out");
      ADD_FAILURE() << "no error for " << params;
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << params << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace periskin::test
