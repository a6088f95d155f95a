// The benchmark function runs and reports what `periskin bench yarp` prints (its numbers
// are not asserted: timing belongs to benchmarks, not tests).
#include <gtest/gtest.h>

#include "plugins/yarp/wire/bench.h"

TEST(yarpBench, ReportsRatesLatenciesAndTheBaselineRatio) {
  const nlohmann::json j = periskin::yarp::bench_skin_stream(0.3);
  for (const char* mode : {"yarp_tcp", "yarp_fast_tcp", "raw_tcp_baseline"}) {
    SCOPED_TRACE(mode);
    ASSERT_TRUE(j.contains(mode));
    EXPECT_GT(j[mode]["messages"].get<std::size_t>(), 0u);
    EXPECT_EQ(j[mode]["messages"], j[mode]["sent"]);
    EXPECT_TRUE(j[mode].contains("latency_us"));
  }
  EXPECT_EQ(j["codec"]["message_bytes"], 3143);
  EXPECT_EQ(j["codec"]["decoded_values"], 384);
  EXPECT_TRUE(j.contains("ratio_tcp_vs_raw"));
}
