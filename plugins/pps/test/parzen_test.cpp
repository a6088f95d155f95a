// Parzen smoothing (eqs. 4-5): the cached field against a direct evaluation.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/rng.h"
#include "plugins/pps/parzen_field.h"
#include "plugins/pps/pps_model.h"

namespace periskin::pps {
namespace {

TaxelHistogram random_histogram(const RepresentationParams& p, uint64_t seed) {
  core::RngStream rng(seed, "test/parzen");
  TaxelHistogram h(p);
  for (int b = 0; b < h.size(); ++b) {
    if (rng.uniform() < 0.3) continue;  // some empty bins
    h.add_counts(b, rng.below(40), rng.below(40));
  }
  return h;
}

// The sum written out by hand from eq. 5 with sigma = bin width, kernels at bin centres.
TEST(Parzen, SumMatchesHandWrittenEq5) {
  const RepresentationParams p;
  TaxelHistogram h(p);
  h.add_counts(2 * 4 + 0, 3, 1);  // r = 0.75 at D bin 2, TTC bin 0
  h.add_counts(5 * 4 + 2, 1, 1);  // r = 0.5 at D bin 5, TTC bin 2
  const double d = 0.03, t = 0.9;
  const double cd0 = -0.1 + 2.5 * 0.0375, ct0 = 0.375, cd1 = -0.1 + 5.5 * 0.0375, ct1 = 2.25 - 0.375 + 0.75 * 0.0;
  auto g = [](double x, double c, double s) { return std::exp(-(x - c) * (x - c) / (2 * s * s)); };
  const double expected = 0.75 * g(d, cd0, 0.0375) * g(t, ct0, 0.75) +
                          0.5 * g(d, cd1, 0.0375) * g(t, 1.875, 0.75);
  (void)ct1;
  EXPECT_NEAR(parzen_sum_direct(h, p, d, t), expected, 1e-15);
}

class ParzenVariants : public ::testing::TestWithParam<int> {};

TEST_P(ParzenVariants, CacheMatchesDirectEvaluation) {
  RepresentationParams p;
  switch (GetParam()) {
    case 0: break;
    case 1: p = RepresentationParams::original_2014(); break;
    case 2: p = RepresentationParams::original_head_2d(); break;
    case 3: p = RepresentationParams::distance_only(); break;
    case 4: p.normalization = Normalization::kNone; break;
    case 5: p.min_count = 10; p.sigma_factor = 0.5; break;
  }
  const TaxelHistogram h = random_histogram(p, 7 + GetParam());
  const SmoothingTables tables(p);
  ParzenCache cache;
  cache.update(h, tables);
  EXPECT_NEAR(cache.scale(), parzen_scale_direct(h, p), 1e-12 * (1 + cache.scale()));
  core::RngStream rng(99, "test/queries");
  double max_a = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double d = rng.uniform(-0.12, 0.22);
    const double t = rng.uniform(-0.5, 3.5);
    const double direct = activation_direct(h, p, d, t);
    EXPECT_NEAR(cache.activation(d, t, tables), direct, 2e-5) << "d=" << d << " ttc=" << t;
    EXPECT_GE(direct, 0.0);
    EXPECT_LE(direct, 1.0);
    max_a = std::max(max_a, direct);
  }
  EXPECT_GT(max_a, 0.1);
}

INSTANTIATE_TEST_SUITE_P(Params, ParzenVariants, ::testing::Range(0, 6));

TEST(Parzen, NormalisationMaps) {
  RepresentationParams p;
  TaxelHistogram h(p);
  h.add_counts(3 * 4 + 1, 2, 2);  // a single bin with r = 0.5
  p.normalization = Normalization::kMaxRatio;
  // The field peaks at the kernel centre, which is a grid node: max = r.
  EXPECT_NEAR(activation_direct(h, p, -0.1 + 3.5 * 0.0375, 1.125), 0.5, 1e-12);
  p.normalization = Normalization::kGridMax;
  EXPECT_NEAR(activation_direct(h, p, -0.1 + 3.5 * 0.0375, 1.125), 1.0, 1e-12);
}

TEST(Parzen, SilentOutsideTheRanges) {
  const RepresentationParams p;
  TaxelHistogram h(p);
  for (int b = 0; b < h.size(); ++b) h.add_counts(b, 1, 0);
  EXPECT_GT(activation_direct(h, p, 0.05, 1.0), 0.5);
  EXPECT_EQ(activation_direct(h, p, 0.05, -0.1), 0.0);  // receding
  EXPECT_EQ(activation_direct(h, p, 0.05, INFINITY), 0.0);  // static
  EXPECT_EQ(activation_direct(h, p, 0.25, 1.0), 0.0);  // beyond the field
  EXPECT_EQ(activation_direct(h, p, -0.15, 1.0), 0.0);
  EXPECT_EQ(activation_direct(TaxelHistogram(p), p, 0.05, 1.0), 0.0);  // nothing learned
}

TEST(Parzen, ModelRebuildsCacheOnlyWhenCountsChange) {
  PpsModel m;
  m.add_part("p", {0});
  EXPECT_EQ(m.activation(0, 0, 0.0, 0.3), 0.0);
  auto& t = m.parts()[0].taxels[0];
  t.histogram.add_positive(0.0, 0.3, m.params());
  EXPECT_FALSE(t.cache.fresh(t.histogram));
  EXPECT_GT(m.activation(0, 0, 0.0, 0.3), 0.9);
  EXPECT_TRUE(t.cache.fresh(t.histogram));
}

}  // namespace
}  // namespace periskin::pps
