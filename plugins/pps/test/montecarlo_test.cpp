// The single-taxel Monte Carlo (Figs 2, 3, 15) and the offset analysis (Fig 8).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "plugins/pps/montecarlo.h"
#include "plugins/pps/montecarlo_run.h"
#include "plugins/pps/offset_analysis.h"

namespace periskin::pps {
namespace {

TEST(MonteCarlo, GeneratorFollowsItsParameters) {
  const MonteCarloParams p = MonteCarloParams::fig2();
  const auto a = generate_montecarlo(p, 42);
  const auto b = generate_montecarlo(p, 42);
  const auto c = generate_montecarlo(p, 43);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_EQ(a[17].samples.back().p_TS, b[17].samples.back().p_TS);  // seeded
  EXPECT_NE(a[17].samples.back().p_TS, c[17].samples.back().p_TS);
  int positives = 0, neighbours = 0;
  for (const auto& o : a) {
    const double r0 = o.start.norm();
    EXPECT_GE(r0, 0.25);
    EXPECT_LE(r0, 0.30);
    EXPECT_LE(std::acos(o.start.z() / r0), 45.0 * M_PI / 180 + 1e-12);
    EXPECT_GE(o.speed_mps, 0.05);
    EXPECT_LE(o.speed_mps, 0.07);
    EXPECT_LE(o.samples.size(), 100u);
    EXPECT_GT(o.samples.size(), 50u);
    EXPECT_NEAR(o.samples[1].t - o.samples[0].t, 0.05, 1e-12);
    EXPECT_LT(o.samples.back().t, o.contact_time_s + 1e-12);
    EXPECT_GT(o.samples.back().t, o.contact_time_s - 0.05);
    positives += o.outcome == McOutcome::kPositive;
    neighbours += o.outcome == McOutcome::kNeighbour;
    EXPECT_EQ(o.outcome == McOutcome::kPositive, o.landing.norm() <= 0.02);
  }
  // Half-normal landing radius, sigma 2.5 cm: P(r < 2 cm) = 0.58 (original data: 0.55).
  EXPECT_NEAR(positives / 500.0, 0.58, 0.07);
  EXPECT_GT(neighbours, 20);
}

struct McResult {
  TaxelOffset offset;
  OfflineLearnStats stats;
};

McResult run(const MonteCarloParams& mc, uint64_t seed) {
  PpsModel m = make_single_taxel_model();
  McResult r;
  r.stats = learn_events(m, montecarlo_events(generate_montecarlo(mc, seed), mc), {},
                         montecarlo_geometry(mc));
  r.offset = taxel_offset(m, 0, 0);
  return r;
}

TEST(MonteCarlo, CleanRidgeCrossesTtcZeroAtDZero) {  // Fig 2
  MonteCarloParams mc = MonteCarloParams::fig2();
  mc.position_noise_sd_m = 0.0;
  for (uint64_t seed : {1, 2, 3}) {
    const auto r = run(mc, seed);
    ASSERT_TRUE(r.offset.valid);
    EXPECT_NEAR(r.offset.offset_m, 0.0, 0.01) << "seed " << seed;
    EXPECT_GT(r.offset.slope_m_per_s, 0.03);  // D falls with TTC: objects at ~6 cm/s
    EXPECT_LT(r.offset.slope_m_per_s, 0.09);
    EXPECT_GT(r.stats.positive_events, 200);
    EXPECT_GT(r.stats.negative_events, 150);
  }
  // Both D/TTC conventions (paper eqs. 1-2, Matlab path length) agree here.
  mc.convention = DistanceConvention::kAlongTrajectory;
  EXPECT_NEAR(run(mc, 1).offset.offset_m, 0.0, 0.01);
}

TEST(MonteCarlo, NoiseAndMinus10cmOffsetShiftAndBroadenTheRidge) {  // Fig 3
  MonteCarloParams clean = MonteCarloParams::fig2();
  clean.position_noise_sd_m = 0.0;
  const MonteCarloParams fig3 = MonteCarloParams::fig3();  // measured values, -0.10 m
  for (uint64_t seed : {1, 2, 3}) {
    const auto c = run(clean, seed);
    const auto n = run(fig3, seed);
    ASSERT_TRUE(n.offset.valid);
    EXPECT_NEAR(n.offset.offset_m, -0.10, 0.02) << "seed " << seed;
    // Broader: the weighted RMS distance of the landscape from its ridge line.
    EXPECT_GT(n.offset.width_m, 1.5 * c.offset.width_m) << "seed " << seed;
  }
  // The same offset applied to the measured positions instead keeps the ridge at D = 0
  // (the trajectory just looks shifted in space): only a D bias moves the crossing.
  MonteCarloParams pos = fig3;
  pos.offset_mode = OffsetMode::kPosition;
  EXPECT_GT(run(pos, 1).offset.offset_m, -0.05);
}

TEST(MonteCarlo, EventsCsvRoundTripLearnsTheSameCounts) {
  MonteCarloParams mc = MonteCarloParams::fig3();
  mc.num_objects = 40;
  const auto events = montecarlo_events(generate_montecarlo(mc, 9), mc);
  const auto back = parse_events_csv(events_to_csv(events), "mc.csv");
  ASSERT_EQ(back.size(), events.size());
  PpsModel a = make_single_taxel_model(), b = make_single_taxel_model();
  learn_events(a, events, {}, montecarlo_geometry(mc));
  learn_events(b, back, {}, montecarlo_geometry(mc));
  const auto& ha = a.parts()[0].taxels[0].histogram;
  const auto& hb = b.parts()[0].taxels[0].histogram;
  // 17 significant digits: the doubles round-trip exactly.
  EXPECT_EQ(ha.positives(), hb.positives());
  EXPECT_EQ(ha.negatives(), hb.negatives());
}

TEST(MonteCarlo, ParamsJsonAndScenarioRunner) {
  const MonteCarloParams f3 = MonteCarloParams::fig3();
  const MonteCarloParams back = montecarlo_params_from_json(to_json(f3), "mc");
  EXPECT_EQ(to_json(back), to_json(f3));
  EXPECT_THROW(montecarlo_params_from_json({{"speed_min_mps", -1.0}}, "mc"), core::InputError);
  EXPECT_THROW(montecarlo_params_from_json({{"colour", 1}}, "mc"), core::InputError);
  MonteCarloParams small = f3;
  small.num_objects = 100;
  const auto run = run_montecarlo(small, 3);
  EXPECT_EQ(run.positives + run.neighbours + run.misses, 100);
  const auto j = to_json(run);
  EXPECT_TRUE(j["taxels"]["taxel/0"].contains("regression_offset_m"));
  EXPECT_EQ(j["learning"]["events"].get<int>(), 100);
}

TEST(OffsetAnalysis, SmoothedFieldSourceAndMinCount) {
  MonteCarloParams mc = MonteCarloParams::fig2();
  mc.num_objects = 100;
  PpsModel m = make_single_taxel_model();
  learn_events(m, montecarlo_events(generate_montecarlo(mc, 4), mc), {}, montecarlo_geometry(mc));
  RegressionParams rp;
  rp.source = RegressionParams::Source::kSmoothedField;
  const auto all = taxel_offset(m, 0, 0, rp);
  ASSERT_TRUE(all.valid);
  rp.min_count = 50;
  const auto strict = taxel_offset(m, 0, 0, rp);
  EXPECT_GT(strict.total_weight, 0.0);
  EXPECT_LT(strict.total_weight, all.total_weight);
  rp = RegressionParams{};
  rp.weight = RegressionParams::Weight::kEstimate;  // the paper's literal weights run too
  EXPECT_TRUE(taxel_offset(m, 0, 0, rp).valid);
  // A distance-only model has no TTC axis: no fit.
  PpsModel m1 = make_single_taxel_model(RepresentationParams::distance_only());
  EXPECT_FALSE(taxel_offset(m1, 0, 0).valid);
}

TEST(OffsetAnalysis, OrthogonalFitOfAKnownLine) {
  // Points on D = -0.1 + 0.05 TTC with equal weights; and a weighted outlier ignored at w=0.
  std::vector<double> x, y, w;
  for (int k = 0; k < 10; ++k) {
    x.push_back(0.3 * k);
    y.push_back(-0.1 + 0.05 * 0.3 * k);
    w.push_back(1.0);
  }
  x.push_back(1.0), y.push_back(5.0), w.push_back(0.0);
  const auto f = weighted_orthogonal_fit(x, y, w);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.intercept, -0.1, 1e-12);
  EXPECT_NEAR(f.slope, 0.05, 1e-12);
  EXPECT_NEAR(f.rms_residual, 0.0, 1e-12);
  EXPECT_FALSE(weighted_orthogonal_fit({1, 2}, {1, 2}, {0, 0}).valid);
}

TEST(OffsetAnalysis, PartStatisticsAsInFig8) {
  // The paper's inner forearm taxels: 2.108 +- 0.765 cm (sample sd).
  const auto s = summarize_offsets("FALi", {0.017088, 0.016249, 0.029899});
  EXPECT_NEAR(s.mean_m, 0.02108, 1e-5);
  EXPECT_NEAR(s.sd_m, 0.00765, 1e-5);
  std::vector<TaxelOffset> t(3);
  t[0] = {"PR", 101, true, 0.018137};
  t[1] = {"PR", 103, true, 0.018680};
  t[2] = {"PR", 118, false, 9.0};  // invalid fits are left out
  const auto parts = part_offsets(t);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].taxels, 2);
  const auto j = offsets_to_json(t, parts);
  EXPECT_NEAR(j["taxels"]["PR/101"]["regression_offset_m"].get<double>(), 0.018137, 1e-12);
  EXPECT_FALSE(j["taxels"]["PR/118"].contains("regression_offset_m"));
  EXPECT_EQ(j["parts"]["PR"]["taxels"].get<int>(), 2);
}

}  // namespace
}  // namespace periskin::pps
