// worlds/external_objects_visual.yaml shortened to 20 s (5 looming approaches, 3 touches):
// the object tracker sees the objects, the gaze follows them, and the learner on visual
// estimates learns a representation close to the one learned from ground truth on the same
// trials: pps_compare's mean |activation difference| over the taxels with data is small and
// the two regression offsets (Fig 8) differ by less than 2 cm. Prints the measures.
// worlds/double_touch_visual.yaml shortened to 12 s (2 touches): the fingertip marker is
// triangulated at almost every pair, both learners train on the same touches, pps_compare
// compares them.
#include <gtest/gtest.h>

#include <iostream>

#include "engine/runner/simulation.h"
#include "engine/world/world_file.h"
#include "tests/support/test_paths.h"

namespace periskin::test {
namespace {

// Runs a world file of worlds/ for `duration` s into a fresh temp folder; the plugins' summaries.
nlohmann::json run_world(const std::string& name, double duration) {
  world::WorldSpec spec = world::load_world_file(source_dir() / ("worlds/" + name + ".yaml"));
  spec.duration = duration;
  const auto out = std::filesystem::temp_directory_path() / ("periskin_" + name);
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  runner::Simulation sim(spec, out);
  sim.run(spec.duration);
  sim.finish();
  return sim.summary()["plugins"];
}

TEST(ExternalObjectsVisual, VisualLearnerIsCloseToTheGroundTruthLearner) {
  const nlohmann::json s = run_world("external_objects_visual", 20.0);
  const auto& tracker = s["object_tracker"];
  const auto& gt = s["pps"]["parts"]["l_forearm"];
  const auto& vis = s["pps_vision"]["parts"]["l_forearm_vision"];
  const auto& cmp = s["pps_compare"];
  std::cout << "tracker: " << tracker["triangulated"] << " of " << tracker["published"] << " pairs triangulated; "
            << "gaze mean error " << s["gaze"]["mean_error_rad"] << " rad\n"
            << "learners: contact onsets " << gt["contact_onsets"] << " / " << vis["contact_onsets"] << ", samples "
            << gt["samples"] << " / " << vis["samples"] << "\n"
            << "pps_compare: " << cmp["taxels_compared"] << " taxels, mean |activation difference| "
            << cmp["mean_abs_activation_difference"] << " (max per taxel " << cmp["max_abs_activation_difference"]
            << "), mean |estimate difference| " << cmp["mean_abs_estimate_difference"] << "; offsets ground truth "
            << cmp["reference_offset_m"] << " m, vision " << cmp["compare_offset_m"] << " m ("
            << cmp["taxels_with_offsets"] << " taxels)\n";
  EXPECT_GT(tracker["triangulated"].get<int>(), tracker["published"].get<int>() / 2);
  EXPECT_GE(gt["contact_onsets"].get<int>(), 2);
  EXPECT_EQ(gt["contact_onsets"], vis["contact_onsets"]);  // the same touches
  EXPECT_GT(vis["samples"].get<int>(), gt["samples"].get<int>() / 2);
  EXPECT_GT(cmp["taxels_compared"].get<int>(), 10);
  EXPECT_GT(cmp["mean_abs_activation_difference"].get<double>(), 0.0);  // vision is not ground truth
  EXPECT_LT(cmp["mean_abs_activation_difference"].get<double>(), 0.05);
  ASSERT_GT(cmp["taxels_with_offsets"].get<int>(), 0);
  EXPECT_LT(std::abs(cmp["offset_difference_m"].get<double>()), 0.02);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::temp_directory_path() / "periskin_external_objects_visual" /
                                      "pps_compare.json"));
}

TEST(DoubleTouchVisual, MarkerLearnerTrainsOnTheSameTouches) {
  const nlohmann::json s = run_world("double_touch_visual", 12.0);
  const auto& tracker = s["marker_tracker"];
  const auto& gt = s["pps"]["parts"]["l_forearm"];
  const auto& vis = s["pps_vision"]["parts"]["l_forearm_vision"];
  const auto& cmp = s["pps_compare"];
  std::cout << "marker: " << tracker["triangulated"] << " of " << tracker["published"] << " pairs triangulated; "
            << "touches " << s["touch"]["touches"] << ", contact onsets " << gt["contact_onsets"] << " / "
            << vis["contact_onsets"] << "; mean |activation difference| " << cmp["mean_abs_activation_difference"]
            << "; offsets " << cmp["reference_offset_m"] << " / " << cmp["compare_offset_m"] << " m\n";
  EXPECT_GT(tracker["triangulated"].get<int>(), tracker["published"].get<int>() * 8 / 10);
  EXPECT_GE(gt["contact_onsets"].get<int>(), 2);
  EXPECT_EQ(gt["contact_onsets"], vis["contact_onsets"]);
  EXPECT_GT(vis["positive_samples"].get<int>(), 0);
  EXPECT_GT(cmp["taxels_compared"].get<int>(), 5);
  EXPECT_LT(cmp["mean_abs_activation_difference"].get<double>(), 0.2);
}

}  // namespace
}  // namespace periskin::test
