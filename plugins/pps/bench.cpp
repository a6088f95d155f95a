#include "plugins/pps/bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "engine/core/rng.h"
#include "plugins/pps/events_csv.h"
#include "plugins/pps/montecarlo.h"
#include "plugins/pps/parzen_field.h"
#include "plugins/pps/pps_model.h"

namespace periskin::pps {
namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

}  // namespace

nlohmann::json bench_activation(int num_taxels) {
  num_taxels = std::max(1, num_taxels);
  const RepresentationParams params = RepresentationParams::original_head_2d();
  // A realistic learned histogram, varied per taxel by a random scale of its counts.
  MonteCarloParams mc = MonteCarloParams::fig2();
  mc.num_objects = 100;
  PpsModel seed_model = make_single_taxel_model(params);
  learn_events(seed_model, montecarlo_events(generate_montecarlo(mc, 1), mc), {},
               montecarlo_geometry(mc));
  const TaxelHistogram& h0 = seed_model.parts()[0].taxels[0].histogram;

  std::vector<int> ids(num_taxels);
  for (int i = 0; i < num_taxels; ++i) ids[i] = i;
  PpsModel model(params);
  model.add_part("bench", ids);
  core::RngStream rng(1, "bench/pps");
  for (auto& t : model.parts()[0].taxels) {
    for (int b = 0; b < t.histogram.size(); ++b)
      t.histogram.add_counts(b, h0.positive(b) * (1 + rng.below(3)), h0.negative(b) * (1 + rng.below(3)));
  }
  model.update_caches();
  std::vector<double> qd(num_taxels), qt(num_taxels), out(num_taxels);
  for (int i = 0; i < num_taxels; ++i) {
    qd[i] = rng.uniform(params.d_min_m, params.d_max_m);
    qt[i] = rng.uniform(params.ttc_min_s, params.ttc_max_s);
  }
  const auto& part = model.parts()[0];
  const auto& tables = model.tables();

  std::vector<double> cached;
  double sink = 0.0;
  for (int rep = 0; rep < 201; ++rep) {
    const auto t0 = Clock::now();
    for (int i = 0; i < num_taxels; ++i) out[i] = part.taxels[i].cache.activation(qd[i], qt[i], tables);
    cached.push_back(us_since(t0));
    sink += out[rep % num_taxels];
  }
  std::vector<double> base;
  double max_diff = 0.0;
  for (int rep = 0; rep < 5; ++rep) {
    const auto t0 = Clock::now();
    for (int i = 0; i < num_taxels; ++i)
      out[i] = activation_direct(part.taxels[i].histogram, params, qd[i], qt[i]);
    base.push_back(us_since(t0));
    sink += out[rep % num_taxels];
  }
  for (int i = 0; i < num_taxels; ++i)
    max_diff = std::max(max_diff, std::abs(out[i] - part.taxels[i].cache.activation(qd[i], qt[i], tables)));
  const double c = median(cached), b = median(base);
  return {{"num_taxels", num_taxels},
          {"bins", {params.d_bins, params.ttc_bins}},
          {"cached_us", c},
          {"baseline_us", b},
          {"speedup", c > 0 ? b / c : 0.0},
          {"cached_ns_per_taxel", 1000.0 * c / num_taxels},
          {"max_abs_diff", max_diff},
          {"repeats", {{"cached", cached.size()}, {"baseline", base.size()}}},
          {"checksum", sink}};
}

nlohmann::json bench_learning(int num_objects) {
  MonteCarloParams mc = MonteCarloParams::fig3();
  mc.num_objects = std::max(1, num_objects);
  std::vector<double> gen, learn;
  uint64_t samples = 0;
  for (int rep = 0; rep < 7; ++rep) {
    auto t0 = Clock::now();
    const auto events = montecarlo_events(generate_montecarlo(mc, 1 + rep), mc);
    gen.push_back(us_since(t0) / 1000.0);
    PpsModel model = make_single_taxel_model();
    t0 = Clock::now();
    const auto st = learn_events(model, events, {}, montecarlo_geometry(mc));
    learn.push_back(us_since(t0) / 1000.0);
    samples = st.samples;
  }
  return {{"num_objects", mc.num_objects},
          {"samples", samples},
          {"learn_ms", median(learn)},
          {"generate_ms", median(gen)}};
}

nlohmann::json bench_pps(int num_taxels) {
  return {{"activation", bench_activation(num_taxels)}, {"learning", bench_learning(500)}};
}

}  // namespace periskin::pps
