// One call for a Monte Carlo scenario (what worlds/single_taxel_montecarlo.yaml needs):
// generate the shower, learn it into a single-taxel model, run the offset analysis.
//
// Output (MonteCarloRun): the learned model (part "taxel", representative 0), the
// learning statistics, the regression (offset_m, width_m, slope) and the outcome counts;
// to_json() gives the summary block (plugins.pps.taxels.0.regression_offset_m and
// plugins.pps.parts.taxel); plot_landscape(run.model, 0, 0, dir) draws it.
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

#include "plugins/pps/learning_rule.h"
#include "plugins/pps/montecarlo.h"
#include "plugins/pps/offset_analysis.h"

namespace periskin::pps {

struct MonteCarloRun {
  PpsModel model;
  OfflineLearnStats stats;
  TaxelOffset offset;
  int positives = 0;
  int neighbours = 0;
  int misses = 0;
};

MonteCarloRun run_montecarlo(const MonteCarloParams& mc, uint64_t seed,
                             const RepresentationParams& representation = {},
                             const LearnerParams& learner = {},
                             const RegressionParams& regression = {});

nlohmann::json to_json(const MonteCarloRun& run);

}  // namespace periskin::pps
