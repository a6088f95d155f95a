// The paper's scenarios end to end, from the world files in worlds/ (Roncone et al. 2016):
// learning from external objects, then avoidance (margin of safety), the same approaches
// with the controller off, reaching, and tactile-motor learning by double touch; and the
// same world and seed giving the same summary. Each test is one ctest entry (see
// tests/CMakeLists.txt): avoidance, controller_off and reaching need the model that
// scenarios.external_objects_learning writes (a ctest fixture). Speed is printed, not
// asserted (speed belongs to benchmarks): summary.json reports realtime_factor and
// cpu_realtime_factor.
#include <gtest/gtest.h>

#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "engine/world/world_override.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

std::filesystem::path out_dir(const std::string& name) { return binary_dir() / "scenarios" / name; }
std::filesystem::path learned_model() { return out_dir("external_objects_learning") / "pps_model.json"; }

/// Runs worlds/<world>.yaml with overrides into build/scenarios/<name>; returns summary.json's object.
nlohmann::json run_world(const std::string& world, const std::string& name,
                         const std::vector<std::string>& overrides = {}, double duration = -1,
                         int64_t seed = -1) {
  world::WorldSpec spec = world::load_world_file(source_dir() / "worlds" / (world + ".yaml"));
  for (const auto& o : overrides) world::apply_param_override(spec, o);
  if (duration > 0) spec.duration = duration;
  if (seed >= 0) spec.seed = static_cast<uint64_t>(seed);
  std::filesystem::remove_all(out_dir(name));
  runner::Simulation sim(std::move(spec), out_dir(name));
  sim.run(sim.spec().duration);
  sim.finish();
  nlohmann::json s = sim.summary();
  std::cout << name << ": " << s["sim_time_s"] << " s simulated, " << s["realtime_factor"]
            << "x real time (wall), " << s["cpu_realtime_factor"] << "x on one core\n";
  return s;
}

void require_model() {
  ASSERT_TRUE(std::filesystem::exists(learned_model()))
      << learned_model() << " is missing: scenarios.external_objects_learning writes it "
      << "(ctest runs it first as a fixture)";
}

void print_margins(const nlohmann::json& s) {
  const auto& m = s["margin_of_safety"];
  std::cout << "approaches " << m["approaches"] << ", contacts " << m["contacts"]
            << ", min distance (m) " << m["min_distance_m"].dump() << "\n";
}

TEST(scenarios, ExternalObjectsLearning) {
  const auto s = run_world("external_objects_learning", "external_objects_learning");
  const auto& m = s["margin_of_safety"];
  // The experimenter touches the skin: (almost) every approach is a touch that trains.
  EXPECT_GE(m["approaches"].get<int>(), 150);
  EXPECT_GE(m["contact_rate"].get<double>(), 0.85) << m.dump(1);
  const auto& parts = s["session"]["learners"]["pps"]["parts"];
  for (const char* part : {"l_forearm", "r_hand"}) {
    EXPECT_GE(parts[part]["contact_onsets"].get<double>(), 30) << part;
    EXPECT_GT(parts[part]["positive_samples"].get<double>(), 1000) << part;
    // The learned ridge crosses TTC = 0 near the skin (D to the ball's surface).
    const double offset = s["plugins"]["pps"]["parts"][part]["mean_offset_m"].get<double>();
    EXPECT_LT(std::abs(offset), 0.04) << part;
  }
  EXPECT_TRUE(std::filesystem::exists(learned_model()));
  EXPECT_TRUE(std::filesystem::exists(out_dir("external_objects_learning") / "pps_landscapes"));
}

TEST(scenarios, AvoidanceKeepsTheMarginOfSafety) {
  require_model();
  const auto s = run_world("avoidance", "avoidance", {"pps.model=" + learned_model().string()});
  print_margins(s);
  const auto& m = s["margin_of_safety"];
  EXPECT_GE(m["approaches"].get<int>(), 40);
  EXPECT_GE(m["no_contact_rate"].get<double>(), 0.95) << m.dump(1);
  for (const char* part : {"left_forearm_inner", "left_forearm_under", "right_palm"}) {
    EXPECT_GE(m["body_parts"][part]["approaches"].get<int>(), 10) << part;
  }
  ASSERT_EQ(s["approaches"].size(), m["approaches"].get<size_t>());
  for (const auto& a : s["approaches"]) {
    EXPECT_TRUE(a.contains("body_part") && a.contains("min_distance_m") && a.contains("contact")) << a.dump();
  }
  // Tables 6 and 7: the arms moved while the field was active, within the 0.2 m sphere.
  ASSERT_TRUE(s.contains("joint_ranges_deg"));
  ASSERT_TRUE(s.contains("end_effector_ranges_m"));
  for (const auto& [chain, c] : s["plugins"]["ctl"]["chains"].items()) {
    EXPECT_LE(c["max_distance_from_home_m"].get<double>(), 0.2 + 0.01) << chain;
    EXPECT_GT(c["time_active_s"].get<double>(), 1.0) << chain;
  }
  EXPECT_TRUE(std::filesystem::exists(out_dir("avoidance") / "timeline.png"));
  EXPECT_TRUE(std::filesystem::exists(out_dir("avoidance") / "timeline.csv"));
}

TEST(scenarios, SameApproachesTouchWithTheControllerOff) {
  require_model();
  const auto s = run_world("avoidance", "controller_off",
                           {"pps.model=" + learned_model().string(), "ctl.behaviour=off"});
  print_margins(s);
  const auto& m = s["margin_of_safety"];
  EXPECT_GE(m["approaches"].get<int>(), 40);
  EXPECT_GE(m["contact_rate"].get<double>(), 0.90) << m.dump(1);
  EXPECT_EQ(s["plugins"]["ctl"]["time_active_s"].get<double>(), 0.0);
}

TEST(scenarios, ReachingTouchesTheSelectedBodyPart) {
  require_model();
  const auto s = run_world("reaching", "reaching", {"pps.model=" + learned_model().string()});
  const auto& r = s["reaching"];
  std::cout << "reaching: " << r.dump() << "\n";
  EXPECT_GE(r["approaches"].get<int>(), 40);
  EXPECT_GE(r["success_rate"].get<double>(), 0.90) << r.dump(1);
}

TEST(scenarios, DoubleTouchLearnsATactileMotorMarginWithoutOffset) {
  const auto s = run_world("double_touch_learning", "double_touch_learning");
  const auto& t = s["self_touch"];
  std::cout << "self touch: " << t.dump() << "\n";
  EXPECT_GE(t["successes"].get<int>(), 50);  // fingertip within 1 cm of the target taxel
  const auto& touch = s["plugins"]["touch"];
  EXPECT_GE(touch["contacts"].get<int>(), 50);  // physical touches the learner trains on
  // The ridge of every well-sampled taxel crosses TTC = 0 within 1.5 cm of D = 0.
  int checked = 0;
  for (const auto& [id, x] : s["plugins"]["pps"]["taxels"].items()) {
    if (!x["valid"].get<bool>() || x["total_weight"].get<double>() < 100) continue;
    EXPECT_LT(std::abs(x["regression_offset_m"].get<double>()), 0.015) << "taxel " << id << ": " << x.dump();
    ++checked;
  }
  EXPECT_GE(checked, 4);
}

TEST(scenarios, SameWorldAndSeedGiveTheSameSummary) {
  // Both runs write into the same folder, so that paths in the summaries agree.
  auto a = run_world("external_objects_learning", "repro", {}, 12.0);
  auto b = run_world("external_objects_learning", "repro", {}, 12.0);
  for (auto* s : {&a, &b}) {
    for (const char* k : {"wall_time_s", "realtime_factor", "cpu_time_s", "cpu_realtime_factor"}) s->erase(k);
    for (auto& [name, p] : (*s)["plugins"].items()) {
      if (p.contains("mean_update_us")) p.erase("mean_update_us");  // timing
    }
  }
  EXPECT_GT(a["approaches"].size(), 2u);
  EXPECT_EQ(a.dump(1), b.dump(1));
  // A different seed gives different approaches.
  auto c = run_world("external_objects_learning", "repro", {}, 12.0, 4);
  EXPECT_NE(a["approaches"].dump(), c["approaches"].dump());
}

}  // namespace
}  // namespace periskin::test
