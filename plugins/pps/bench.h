// Benchmarks of the PPS core, for `periskin bench pps` (never timed in unit tests).
//
// bench_activation(num_taxels): one activation update = a query of every taxel at its own
// (D, TTC) (random, inside the ranges; histograms learned from the Monte Carlo, so the
// fields are realistic). Reports, in microseconds per update (median of repeats):
//   cached_us    the cached separable field (ParzenCache, SmoothingTables)
//   baseline_us  the original software's way, recomputing the smoothed field's
//                normaliser over the grid and the kernel sum on every query
//                (activation_direct, original 2D parameters: 16 x 8 grid)
//   speedup      baseline_us / cached_us
// and max_abs_diff between the two (they evaluate the same formula).
// bench_learning(num_objects): learning num_objects Monte Carlo trajectories for one
// taxel (learn_events), milliseconds (median), plus generation time.
#pragma once

#include <nlohmann/json.hpp>

namespace periskin::pps {

nlohmann::json bench_activation(int num_taxels = 4000);
nlohmann::json bench_learning(int num_objects = 500);
/// Both, as {"activation": ..., "learning": ...}.
nlohmann::json bench_pps(int num_taxels = 4000);

}  // namespace periskin::pps
