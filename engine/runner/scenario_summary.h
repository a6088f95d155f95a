// The paper-level statistics of a run (Roncone et al. 2016: margin of safety, reaching
// success, Tables 5-7), gathered from what the plugins report in their summaries, for the
// top level of summary.json. Plugins stay independent: this only reads their JSON.
//
// Read from `plugins.<instance>` (any plugin type):
//   approaches  list of {body_part, min_distance_m, contact, [selected_part, selected_contact]}
//               (the looming stimulus)                      -> approaches, margin_of_safety, reaching
//   trials      list of {success, min_distance_m}  (double_touch) -> self_touch
//   parts.<part>.{representatives, samples, positive_samples, negative_samples} with
//               type "pps"                                  -> session (Table 5)
//   chains.<chain>.{joint_ranges, end_effector_ranges_root} with type "controller"
//                                                           -> joint_ranges_deg (Table 6),
//                                                              end_effector_ranges_m (Table 7)
// Keys whose inputs are absent are left out.
#pragma once

#include <nlohmann/json.hpp>

namespace periskin::runner {

/// `plugins` is summary.json's `plugins` object; `sim_time_s` the simulated time.
nlohmann::json scenario_summary(const nlohmann::json& plugins, double sim_time_s);

}  // namespace periskin::runner
