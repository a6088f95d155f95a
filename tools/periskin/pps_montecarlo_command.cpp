// `periskin pps-montecarlo`: the single-taxel Monte Carlo (paper Figs 2-3, 15) as an
// events CSV for `periskin learn`.
//
//   periskin pps-montecarlo [--scenario clean|fig2|fig3|paper] [--seed N] [--objects N]
//                           --out EVENTS.csv [--params-out PARAMS.json]
// PARAMS.json is the matching `periskin learn --params` file (no receptive-field cone,
// and the Fig 3 systematic D offset, which acts on D and so is not in the positions).
#include <iostream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "plugins/pps/montecarlo.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

struct McOptions {
  std::string scenario = "fig2", out, params_out;
  uint64_t seed = 1;
  int objects = 500;
};

int run_mc(const McOptions& o) {
  pps::MonteCarloParams p;
  if (o.scenario == "clean") {
    p = pps::MonteCarloParams::fig2();
    p.position_noise_sd_m = 0.0;
  } else if (o.scenario == "fig2") {
    p = pps::MonteCarloParams::fig2();
  } else if (o.scenario == "fig3") {
    p = pps::MonteCarloParams::fig3();
  } else if (o.scenario == "paper") {
    p = pps::MonteCarloParams::paper();
  } else {
    throw core::InputError("--scenario: expected clean, fig2, fig3 or paper, found '" + o.scenario + "'");
  }
  if (o.objects < 1) throw core::InputError("--objects: expected a positive count");
  p.num_objects = o.objects;
  const auto objects = pps::generate_montecarlo(p, o.seed);
  const auto events = pps::montecarlo_events(objects, p);
  core::write_file_atomic(o.out, pps::events_to_csv(events));
  if (!o.params_out.empty()) {
    const nlohmann::json j = {{"geometry", pps::to_json(pps::montecarlo_geometry(p))}};
    core::write_file_atomic(o.params_out, j.dump(1) + "\n");
  }
  int pos = 0;
  for (const auto& e : events) pos += e.touched;
  std::cout << nlohmann::json({{"events", events.size()},
                               {"positive", pos},
                               {"negative", static_cast<int>(events.size()) - pos},
                               {"seed", o.seed},
                               {"params", pps::to_json(p)}})
                   .dump(1)
            << "\n";
  return 0;
}

CommandAction setup_mc(CLI::App& app) {
  auto o = std::make_shared<McOptions>();
  app.add_option("--scenario", o->scenario, "clean, fig2 (default), fig3 or paper");
  app.add_option("--seed", o->seed, "random seed (default 1)");
  app.add_option("--objects", o->objects, "number of thrown objects (default 500)");
  app.add_option("--out", o->out, "events CSV to write")->required();
  app.add_option("--params-out", o->params_out, "matching `periskin learn --params` file");
  return [o] { return run_mc(*o); };
}

}  // namespace

PERISKIN_CLI_COMMAND("pps-montecarlo", "generate single-taxel Monte Carlo stimulus events (Figs 2-3)",
                     setup_mc);

}  // namespace periskin::cli
