// periskin bench yarp: messages per second and latency of the 384-double skin stream on
// loopback (tcp and fast_tcp), with a raw TCP send of the same bytes as the same-run
// baseline (plugins/yarp/wire/bench.h).
#include "plugins/yarp/wire/bench.h"
#include "tools/bench/bench_registry.h"

namespace periskin::bench {
namespace {

nlohmann::json yarp_bench(const BenchOptions& opt) {
  return yarp::bench_skin_stream(std::max(0.2, 3.0 * opt.scale));
}

PERISKIN_BENCH("yarp", "skin stream (384 doubles + Stamp) messages/s and latency on loopback",
               yarp_bench);

}  // namespace
}  // namespace periskin::bench
