// periskin bench pps: activation update for 4000 taxels (cached smoothed field) against the
// original software's recompute-on-every-query approach in the same run, and the time to
// learn 500 Monte Carlo trajectories (plugins/pps/bench.h).
#include "plugins/pps/bench.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

nlohmann::json pps_bench(const BenchOptions& opt) {
  return pps::bench_pps(std::max(100, static_cast<int>(4000 * std::min(1.0, opt.scale * 4))));
}

PERISKIN_BENCH("pps", "PPS activation update for 4000 taxels vs recompute-per-query; learning time",
               pps_bench);

}  // namespace
}  // namespace periskin::bench
