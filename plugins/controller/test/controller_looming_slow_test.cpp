// The controller against real looming objects (plugins/stimulus looming) on robots/icub, with a
// ground-truth stand-in for the PPS learner: the margin of safety comes from the controller,
// not from the stimulus — with avoidance on, the objects do not touch the forearm; with the
// controller off, the same approaches do.
#include <gtest/gtest.h>

#include <fstream>

#include "engine/bus/msgs/taxel_activations.h"
#include "engine/plugin/registry.h"
#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

// Ground-truth activations: for every world object marked `stimulus` (spheres), per taxel,
// 1 - d / 0.2 while the object's surface is within d < 0.2 m in front of the taxel and its
// time to contact is in (0, 3] s; else 0. Published PostStep.
class TruthActivations : public plugin::Plugin {
 public:
  static plugin::Schema schema() {
    using plugin::ParamType;
    plugin::Schema s;
    s.add("part", ParamType::kString, "part name");
    s.add("frame", ParamType::kString, "attachment frame");
    s.add("taxels", ParamType::kDoubleList, "per taxel: position (3) and normal (3) in F").range(-1, 1);
    return s;
  }
  void configure(plugin::ConfigureContext& ctx) override {
    const auto& p = ctx.params();
    msg_.part = p.get_string("part");
    msg_.robot = "icub";
    msg_.frame = p.get_string("frame");
    const auto v = p.get_doubles("taxels");
    for (size_t i = 0; i + 5 < v.size(); i += 6) {
      msg_.taxel_ids.push_back(static_cast<int>(i / 6));
      msg_.p_F.emplace_back(v[i], v[i + 1], v[i + 2]);
      msg_.n_F.push_back(Vec3(v[i + 3], v[i + 4], v[i + 5]).normalized());
      msg_.activation.push_back(0.0);
    }
    pub_ = ctx.bus().advertise<msgs::TaxelActivations>("pps/" + msg_.part + "/activations");
  }
  void post_step(plugin::PostStepContext& ctx) override {
    const auto& w = ctx.world();
    const Pose X_WF = w.frame_pose("icub", msg_.frame);
    for (size_t i = 0; i < msg_.p_F.size(); ++i) {
      double a = 0.0;
      const Vec3 p_T = X_WF * msg_.p_F[i];
      const Vec3 n_W = X_WF.linear() * msg_.n_F[i];
      const Vec3 v_T = w.point_velocity("icub", msg_.frame, msg_.p_F[i]);
      for (world::BodyId id : w.body_ids()) {
        const auto& info = w.info(id);
        if (!info.stimulus || info.kind != world::BodyKind::kObject) continue;
        const Vec3 s = w.pose(id).translation() - p_T;
        const double d = std::max(0.0, s.norm() - info.shape.radius);
        const double approach = -(w.linear_velocity(id) - v_T).dot(s.normalized());
        const double ttc = approach > 1e-6 ? d / approach : 1e9;
        if (s.dot(n_W) > 0 && d < 0.2 && ttc <= 3.0) a = std::max(a, 1.0 - d / 0.2);
      }
      msg_.activation[i] = a;
    }
    pub_.publish(msg_);
  }

 private:
  msgs::TaxelActivations msg_;
  bus::Publisher<msgs::TaxelActivations> pub_;
};
PERISKIN_PLUGIN(TruthActivations, "test_truth_activations", "test: ground-truth PPS activations")

std::string taxels() {
  // 3 x 3 taxels on the forearm's side facing up at home (around -z of getH(7)).
  std::string s = "[";
  for (double y : {-0.03, -0.07, -0.11})
    for (double deg : {-60.0, -90.0, -120.0}) {
      const double th = deg * M_PI / 180;
      const Vec3 n(std::cos(th), 0, std::sin(th));
      const Vec3 p = Vec3(0, y, 0.007) + 0.037 * n;
      for (double x : {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()}) s += std::to_string(x) + ", ";
    }
  s.resize(s.size() - 2);
  return s + "]";
}

nlohmann::json run_approaches(const std::string& behaviour, int count) {
  const std::string text =
      "name: controller_looming\nseed: 11\nrobots:\n  - name: icub\n    urdf: " +
      (source_dir() / "robots/icub/icub.urdf").string() +
      "\n    initial_joints: {l_shoulder_pitch: -0.5236, l_shoulder_roll: 0.5236, l_elbow: 0.7854,"
      " r_shoulder_pitch: -0.5236, r_shoulder_roll: 0.5236, r_elbow: 0.7854}\n"
      "plugins:\n"
      "  - type: looming\n    name: loom\n    params: {frame: l_forearm_dh_frame, target: [0, -0.07, -0.03],"
      " normal: [0, 0, -1], body_part: left_forearm, count: " + std::to_string(count) +
      ", start_delay_s: 0.2, pause_s: 1.5, hold_s: 0.3, speed: [0.1, 0.15], start_distance: [0.3, 0.4],"
      " cone_half_angle_deg: 20, landing_radius: 0.01, size: [0.02, 0.03], motion: approach_retreat}\n"
      "  - type: test_truth_activations\n    name: pps\n    rate_hz: 50\n    params: {part: l_forearm,"
      " frame: l_forearm_dh_frame, taxels: " + taxels() + "}\n"
      "  - type: controller\n    name: ctl\n    rate_hz: 100\n    params: {parts: [l_forearm], behaviour: " +
      behaviour + "}\n";
  const auto dir = std::filesystem::temp_directory_path() / "periskin_controller_looming_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / (behaviour + ".yaml");
  std::ofstream(file) << text;
  runner::Simulation sim(world::load_world_file(file), dir / ("out_" + behaviour));
  // Per approach at most 2 * 0.4 / 0.1 + 0.3 + 1.5 s.
  sim.run(0.2 + count * 9.8);
  sim.finish();
  return sim.summary()["plugins"];
}

TEST(controller_looming, AvoidanceKeepsTheMarginWhileTheSameApproachesTouchWithoutIt) {
  const int count = 4;
  const auto off = run_approaches("off", count);
  const auto avoid = run_approaches("avoid", count);
  ASSERT_EQ(off["loom"]["approaches"].size(), static_cast<size_t>(count)) << off.dump(1);
  ASSERT_EQ(avoid["loom"]["approaches"].size(), static_cast<size_t>(count)) << avoid.dump(1);
  int touched_off = 0, touched_avoid = 0;
  double min_avoid = 1e9;
  for (int i = 0; i < count; ++i) {
    const auto& a = off["loom"]["approaches"][i];
    const auto& b = avoid["loom"]["approaches"][i];
    EXPECT_TRUE(a["completed"].get<bool>());
    EXPECT_TRUE(b["completed"].get<bool>());
    EXPECT_EQ(a["speed_mps"], b["speed_mps"]);  // the same approaches (same seed, own stream)
    touched_off += a["contact"].get<bool>();
    touched_avoid += b["contact"].get<bool>();
    min_avoid = std::min(min_avoid, b["min_distance_m"].get<double>());
  }
  RecordProperty("min_distance_avoid_m", std::to_string(min_avoid));
  EXPECT_EQ(touched_off, count) << off["loom"].dump(1);
  EXPECT_EQ(touched_avoid, 0) << avoid["loom"].dump(1) << avoid["ctl"].dump(1);
  EXPECT_GT(min_avoid, 0.005);
  EXPECT_EQ(avoid["ctl"]["approaches_handled"].get<int>() >= count, true) << avoid["ctl"].dump(1);
  EXPECT_EQ(off["ctl"]["approaches_handled"].get<int>(), 0);
}

}  // namespace
}  // namespace periskin::test
