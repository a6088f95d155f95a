// scenario_summary: the top-level statistics of summary.json computed from plugin summaries.
#include "engine/runner/scenario_summary.h"

#include <gtest/gtest.h>

namespace periskin::runner {
namespace {

nlohmann::json approach(const std::string& part, double d, bool contact, bool completed = true) {
  return {{"body_part", part}, {"min_distance_m", d}, {"contact", contact}, {"completed", completed}};
}

TEST(ScenarioSummary, MarginOfSafetyOverCompletedApproaches) {
  nlohmann::json plugins;
  plugins["loom"] = {{"type", "looming"},
                     {"approaches", {approach("arm", 0.10, false), approach("arm", 0.0, true),
                                     approach("palm", 0.05, false), approach("palm", 0.20, false),
                                     approach("palm", 0.0, true, false)}}};
  const auto s = scenario_summary(plugins, 12.5);
  ASSERT_EQ(s["approaches"].size(), 4u);
  EXPECT_EQ(s["approaches"][0]["stimulus"], "loom");
  const auto& m = s["margin_of_safety"];
  EXPECT_EQ(m["approaches"], 4);
  EXPECT_EQ(m["contacts"], 1);
  EXPECT_EQ(m["incomplete"], 1);
  EXPECT_DOUBLE_EQ(m["no_contact_rate"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(m["min_distance_m"]["min"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(m["min_distance_m"]["max"].get<double>(), 0.20);
  EXPECT_DOUBLE_EQ(m["min_distance_m"]["median"].get<double>(), 0.075);
  EXPECT_DOUBLE_EQ(m["min_distance_m"]["mean"].get<double>(), 0.0875);
  EXPECT_NEAR(m["min_distance_m"]["p05"].get<double>(), 0.0075, 1e-12);  // 0.15 of the way to 0.05
  EXPECT_EQ(m["body_parts"]["arm"]["contacts"], 1);
  EXPECT_DOUBLE_EQ(m["body_parts"]["palm"]["no_contact_rate"].get<double>(), 1.0);
  EXPECT_FALSE(s.contains("reaching"));
  EXPECT_EQ(s["session"]["trials"], 4);
  EXPECT_DOUBLE_EQ(s["session"]["simulated_time_s"].get<double>(), 12.5);
}

TEST(ScenarioSummary, ReachingCountsContactsWithTheSelectedPart) {
  nlohmann::json a = approach("arm", 0.0, true), b = approach("arm", 0.0, true), c = approach("palm", 0.1, false);
  a["selected_part"] = "l_forearm", a["selected_contact"] = true;
  b["selected_part"] = "r_hand", b["selected_contact"] = false;  // touched another part
  c["selected_part"] = "", c["selected_contact"] = false;        // nothing selected
  nlohmann::json plugins;
  plugins["loom"] = {{"approaches", {a, b, c}}};
  const auto r = scenario_summary(plugins, 1.0)["reaching"];
  EXPECT_EQ(r["approaches"], 3);
  EXPECT_EQ(r["with_selection"], 2);
  EXPECT_EQ(r["contacts_with_selected_part"], 1);
  EXPECT_DOUBLE_EQ(r["success_rate"].get<double>(), 1.0 / 3.0);
}

TEST(ScenarioSummary, SelfTouchSessionAndRanges) {
  nlohmann::json plugins;
  plugins["touch"] = {{"trials", {{{"success", true}, {"min_distance_m", 0.001}, {"completed", true}},
                                  {{"success", false}, {"min_distance_m", 0.03}, {"completed", true}},
                                  {{"success", false}, {"min_distance_m", 0.2}, {"completed", false}}}}};
  plugins["pps"] = {{"type", "pps"},
                    {"learning", true},
                    {"parts", {{"l_forearm", {{"representatives", 4}, {"samples", 100}, {"positive_samples", 30},
                                              {"negative_samples", 50}, {"contact_onsets", 2}}}}}};
  plugins["ctl"] = {{"type", "controller"},
                    {"chains", {{"l_forearm", {{"joint_ranges", {{"l_elbow", {{"min_deg", 10}, {"max_deg", 40}}}}},
                                               {"end_effector_ranges_root", {{"l_hand", {{"min_m", {0, 0, 0}}}}}}}}}}};
  const auto s = scenario_summary(plugins, 30.0);
  EXPECT_EQ(s["self_touch"]["trials"], 2);
  EXPECT_EQ(s["self_touch"]["successes"], 1);
  EXPECT_EQ(s["self_touch"]["incomplete"], 1);
  const auto& p = s["session"]["learners"]["pps"]["parts"]["l_forearm"];
  EXPECT_DOUBLE_EQ(p["training_samples_per_taxel"].get<double>(), 20.0);
  EXPECT_EQ(s["session"]["trials"], 2);
  EXPECT_EQ(s["joint_ranges_deg"]["ctl/l_forearm"]["l_elbow"]["max_deg"], 40);
  EXPECT_TRUE(s["end_effector_ranges_m"].contains("ctl/l_forearm"));
  EXPECT_FALSE(s.contains("approaches"));
}

TEST(ScenarioSummary, NothingToReportIsEmpty) {
  nlohmann::json plugins;
  plugins["gt"] = {{"type", "ground_truth"}};
  EXPECT_TRUE(scenario_summary(plugins, 1.0).empty());
}

}  // namespace
}  // namespace periskin::runner
