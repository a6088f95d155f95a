// Benchmark of the skin stream on loopback, for `periskin bench yarp` (not a test).
#pragma once

#include <nlohmann/json.hpp>

namespace periskin::yarp {

/// Streams 384-double skin Vectors with Stamps from an OutputPort to an InputPort on
/// 127.0.0.1 over tcp and fast_tcp, one message in flight (each written once the last
/// one arrived), and, as the baseline, the same bytes over a raw TCP socket. Spends about
/// `seconds` in total. Returns messages per second, latency percentiles (microseconds),
/// encode/decode cost, and the ratio of each port mode's rate to the raw baseline.
nlohmann::json bench_skin_stream(double seconds);

}  // namespace periskin::yarp
