// Binning edges and the eq. 3 estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "plugins/pps/taxel_histogram.h"

namespace periskin::pps {
namespace {

TEST(Histogram, BinEdgesOfThePaperRanges) {
  const RepresentationParams p;  // D [-0.1, 0.2] m in 8 bins, TTC [0, 3] s in 4 bins
  EXPECT_DOUBLE_EQ(p.d_bin_width(), 0.0375);
  EXPECT_DOUBLE_EQ(p.ttc_bin_width(), 0.75);
  EXPECT_EQ(bin_index(-0.1, -0.1, 0.2, 8), 0);
  EXPECT_EQ(bin_index(-0.0625 - 1e-12, -0.1, 0.2, 8), 0);
  EXPECT_EQ(bin_index(-0.0625 + 1e-12, -0.1, 0.2, 8), 1);
  EXPECT_EQ(bin_index(0.0, -0.1, 0.2, 8), 2);  // [-0.025, 0.0125)
  EXPECT_EQ(bin_index(0.0125 + 1e-12, -0.1, 0.2, 8), 3);
  EXPECT_EQ(bin_index(0.2, -0.1, 0.2, 8), 7);  // upper edge closed: last bin
  EXPECT_EQ(bin_index(0.2 + 1e-9, -0.1, 0.2, 8), std::nullopt);
  EXPECT_EQ(bin_index(-0.1 - 1e-9, -0.1, 0.2, 8), std::nullopt);
  EXPECT_EQ(bin_index(std::nan(""), -0.1, 0.2, 8), std::nullopt);
  EXPECT_EQ(bin_index(0.75, 0.0, 3.0, 4), 1);
  EXPECT_EQ(bin_index(3.0, 0.0, 3.0, 4), 3);

  TaxelHistogram h(p);
  EXPECT_EQ(h.size(), 32);
  EXPECT_EQ(h.bin_of(0.0, 0.0, p), 2 * 4 + 0);
  EXPECT_EQ(h.bin_of(0.19, 2.9, p), 7 * 4 + 3);
  EXPECT_EQ(h.bin_of(0.05, -0.01, p), std::nullopt);  // receding
  EXPECT_EQ(h.bin_of(0.05, std::numeric_limits<double>::infinity(), p), std::nullopt);  // static
  EXPECT_FALSE(h.add_positive(0.3, 1.0, p));
  EXPECT_EQ(h.total_positive(), 0u);
}

TEST(Histogram, DistanceOnlyIgnoresTtc) {
  const auto p = RepresentationParams::distance_only();
  TaxelHistogram h(p);
  EXPECT_EQ(h.size(), 20);
  EXPECT_EQ(h.bin_of(0.0, -5.0, p), 6);  // [-0.01, 0.005)
  EXPECT_TRUE(h.add_negative(0.0, std::numeric_limits<double>::infinity(), p));
}

TEST(Histogram, FrequentistEstimateEq3) {
  const RepresentationParams p;
  TaxelHistogram h(p);
  for (int k = 0; k < 3; ++k) h.add_positive(0.05, 1.0, p);
  h.add_negative(0.05, 1.0, p);
  const int b = *h.bin_of(0.05, 1.0, p);
  EXPECT_DOUBLE_EQ(h.estimate(b), 0.75);
  EXPECT_DOUBLE_EQ(h.estimate(b, 5), 0.0);  // below the minimum count
  EXPECT_DOUBLE_EQ(h.estimate(0), 0.0);     // empty bin
  h.add_negative(0.05, 1.0, p);
  EXPECT_DOUBLE_EQ(h.estimate(b, 5), 0.6);
  const uint64_t rev = h.revision();
  h.clear();
  EXPECT_GT(h.revision(), rev);
  EXPECT_EQ(h.total_negative(), 0u);
}

}  // namespace
}  // namespace periskin::pps
