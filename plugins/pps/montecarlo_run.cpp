#include "plugins/pps/montecarlo_run.h"

namespace periskin::pps {

MonteCarloRun run_montecarlo(const MonteCarloParams& mc, uint64_t seed,
                             const RepresentationParams& representation,
                             const LearnerParams& learner, const RegressionParams& regression) {
  MonteCarloRun run{make_single_taxel_model(representation), {}, {}, 0, 0, 0};
  const auto objects = generate_montecarlo(mc, seed);
  for (const auto& o : objects) {
    run.positives += o.outcome == McOutcome::kPositive;
    run.neighbours += o.outcome == McOutcome::kNeighbour;
    run.misses += o.outcome == McOutcome::kMiss;
  }
  run.stats = learn_events(run.model, montecarlo_events(objects, mc), learner, montecarlo_geometry(mc));
  run.offset = taxel_offset(run.model, 0, 0, regression);
  return run;
}

nlohmann::json to_json(const MonteCarloRun& run) {
  const std::vector<TaxelOffset> taxels = {run.offset};
  nlohmann::json j = offsets_to_json(taxels, part_offsets(taxels));
  j["learning"] = to_json(run.stats);
  j["outcomes"] = {{"positive", run.positives}, {"neighbour", run.neighbours}, {"miss", run.misses}};
  return j;
}

}  // namespace periskin::pps
