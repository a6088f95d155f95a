#include "engine/runner/scenario_summary.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace periskin::runner {
namespace {

/// min, 5th percentile, median, mean, max of a non-empty sample (linear interpolation).
nlohmann::json stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  auto quantile = [&](double q) {
    const double x = q * (v.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(x));
    const size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (x - i) * (v[j] - v[i]);
  };
  double sum = 0.0;
  for (double x : v) sum += x;
  return {{"min", v.front()}, {"p05", quantile(0.05)}, {"median", quantile(0.5)},
          {"mean", sum / v.size()}, {"max", v.back()}};
}

double number(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>() : 0.0;
}

}  // namespace

nlohmann::json scenario_summary(const nlohmann::json& plugins, double sim_time_s) {
  nlohmann::json out = nlohmann::json::object();
  nlohmann::json approaches = nlohmann::json::array();
  nlohmann::json self_trials = nlohmann::json::array();
  int incomplete_approaches = 0, incomplete_trials = 0;  // cut off by the end of the run
  for (const auto& [instance, p] : plugins.items()) {
    if (p.contains("approaches") && p["approaches"].is_array()) {
      for (auto a : p["approaches"]) {
        a["stimulus"] = instance;
        if (a.value("completed", true)) approaches.push_back(a); else ++incomplete_approaches;
      }
    }
    if (p.contains("trials") && p["trials"].is_array()) {
      for (const auto& t : p["trials"]) {
        if (t.value("completed", true)) self_trials.push_back(t); else ++incomplete_trials;
      }
    }
  }

  // Margin of safety: approaches that ended without contact, and how close they came.
  if (!approaches.empty()) {
    out["approaches"] = approaches;
    std::vector<double> d;
    int contacts = 0;
    std::map<std::string, std::pair<int, int>> per_part;  // label -> (approaches, contacts)
    std::map<std::string, std::vector<double>> per_part_d;
    for (const auto& a : approaches) {
      const bool c = a.value("contact", false);
      contacts += c ? 1 : 0;
      const std::string part = a.value("body_part", std::string());
      per_part[part].first += 1;
      per_part[part].second += c ? 1 : 0;
      if (a.contains("min_distance_m") && a["min_distance_m"].is_number()) {
        d.push_back(a["min_distance_m"].get<double>());
        per_part_d[part].push_back(d.back());
      }
    }
    const int n = static_cast<int>(approaches.size());
    nlohmann::json m = {{"approaches", n},
                        {"contacts", contacts},
                        {"without_contact", n - contacts},
                        {"no_contact_rate", double(n - contacts) / n},
                        {"contact_rate", double(contacts) / n},
                        {"incomplete", incomplete_approaches}};
    if (!d.empty()) m["min_distance_m"] = stats(d);
    nlohmann::json parts = nlohmann::json::object();
    for (const auto& [part, nc] : per_part) {
      parts[part] = {{"approaches", nc.first}, {"contacts", nc.second},
                     {"no_contact_rate", double(nc.first - nc.second) / nc.first}};
      if (!per_part_d[part].empty()) parts[part]["min_distance_m"] = stats(per_part_d[part]);
    }
    m["body_parts"] = parts;
    out["margin_of_safety"] = m;

    // Reaching: the object touched the body part that the PPS activation selected.
    int recorded = 0, selected = 0, hits = 0;
    for (const auto& a : approaches) {
      if (!a.contains("selected_part")) continue;
      ++recorded;
      if (a["selected_part"].get<std::string>().empty()) continue;
      ++selected;
      hits += a.value("selected_contact", false) ? 1 : 0;
    }
    if (recorded > 0) {
      out["reaching"] = {{"approaches", recorded},
                         {"with_selection", selected},
                         {"contacts_with_selected_part", hits},
                         {"success_rate", double(hits) / recorded}};
    }
  }

  // Self-touch trials (double touch).
  if (!self_trials.empty()) {
    int ok = 0;
    std::vector<double> d;
    for (const auto& t : self_trials) {
      ok += t.value("success", false) ? 1 : 0;
      if (t.contains("min_distance_m") && t["min_distance_m"].is_number()) d.push_back(t["min_distance_m"].get<double>());
    }
    out["self_touch"] = {{"trials", self_trials.size()},
                         {"successes", ok},
                         {"success_rate", double(ok) / self_trials.size()},
                         {"incomplete", incomplete_trials}};
    if (!d.empty()) out["self_touch"]["min_distance_m"] = stats(d);
  }

  // Table 5: the learning session per learner and skin part.
  nlohmann::json learners = nlohmann::json::object();
  for (const auto& [instance, p] : plugins.items()) {
    if (p.value("type", std::string()) != "pps" || !p.contains("parts")) continue;
    nlohmann::json parts = nlohmann::json::object();
    for (const auto& [part, s] : p["parts"].items()) {
      const double reps = std::max(1.0, number(s, "representatives"));
      const double pos = number(s, "positive_samples"), neg = number(s, "negative_samples");
      parts[part] = {{"representatives", number(s, "representatives")},
                     {"buffered_samples", number(s, "samples")},
                     {"positive_samples", pos},
                     {"negative_samples", neg},
                     {"training_samples_per_taxel", (pos + neg) / reps},
                     {"contact_onsets", number(s, "contact_onsets")}};
    }
    learners[instance] = {{"learning", p.value("learning", true)}, {"parts", parts}};
  }
  const int trials = static_cast<int>(approaches.size() + self_trials.size());
  if (!learners.empty() || trials > 0) {
    out["session"] = {{"simulated_time_s", sim_time_s}, {"trials", trials}, {"learners", learners}};
  }

  // Tables 6 and 7: ranges reached by the controllers' chains while active.
  nlohmann::json joints = nlohmann::json::object(), ee = nlohmann::json::object();
  for (const auto& [instance, p] : plugins.items()) {
    if (p.value("type", std::string()) != "controller" || !p.contains("chains")) continue;
    for (const auto& [chain, c] : p["chains"].items()) {
      const std::string key = instance + "/" + chain;
      if (c.contains("joint_ranges") && !c["joint_ranges"].empty()) joints[key] = c["joint_ranges"];
      if (c.contains("end_effector_ranges_root") && !c["end_effector_ranges_root"].empty()) {
        ee[key] = c["end_effector_ranges_root"];
      }
    }
  }
  if (!joints.empty()) out["joint_ranges_deg"] = joints;
  if (!ee.empty()) out["end_effector_ranges_m"] = ee;
  return out;
}

}  // namespace periskin::runner
