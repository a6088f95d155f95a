// `periskin pps-offsets`: the systematic-offset analysis of paper Fig 8 on a model.
//
//   periskin pps-offsets MODEL(.json|.ini) [--weights positive|estimate]
//                        [--scaling raw|bin-width] [--min-count N] [--out FILE.json]
// Prints (and optionally writes) {"taxels": {"<part>/<id>": {"regression_offset_m", ...}},
// "parts": {"<part>": {"mean_offset_m", "sd_offset_m"}}} (plugins/pps/offset_analysis.h).
#include <iostream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "plugins/pps/model_file.h"
#include "plugins/pps/offset_analysis.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

struct OffsetOptions {
  std::string model, weights = "positive", scaling = "raw", out;
  uint64_t min_count = 0;
};

int run_offsets(const OffsetOptions& o) {
  pps::RegressionParams rp;
  if (o.weights == "positive") rp.weight = pps::RegressionParams::Weight::kPositiveCount;
  else if (o.weights == "estimate") rp.weight = pps::RegressionParams::Weight::kEstimate;
  else throw core::InputError("--weights: expected positive or estimate, found '" + o.weights + "'");
  if (o.scaling == "raw") rp.scaling = pps::RegressionParams::Scaling::kNone;
  else if (o.scaling == "bin-width") rp.scaling = pps::RegressionParams::Scaling::kBinWidth;
  else throw core::InputError("--scaling: expected raw or bin-width, found '" + o.scaling + "'");
  rp.min_count = o.min_count;
  const pps::PpsModel model = pps::load_model_any(o.model);
  if (model.params().modality != pps::Modality::kDistanceTtc)
    throw core::InputError(o.model + ": the offset analysis needs a 2D (D, TTC) model");
  const auto taxels = pps::model_offsets(model, rp);
  const auto j = pps::offsets_to_json(taxels, pps::part_offsets(taxels));
  if (!o.out.empty()) core::write_file_atomic(o.out, j.dump(1) + "\n");
  std::cout << j.dump(1) << "\n";
  return 0;
}

CommandAction setup_offsets(CLI::App& app) {
  auto o = std::make_shared<OffsetOptions>();
  app.add_option("model", o->model, "model file (.json, or the original .ini)")->required();
  app.add_option("--weights", o->weights, "positive (default: positive counts) or estimate (eq. 3, the paper's text)");
  app.add_option("--scaling", o->scaling, "raw (default: m and s) or bin-width");
  app.add_option("--min-count", o->min_count, "bins with fewer samples weigh 0 (default: the model's)");
  app.add_option("--out", o->out, "also write the JSON here");
  return [o] { return run_offsets(*o); };
}

}  // namespace

PERISKIN_CLI_COMMAND("pps-offsets", "systematic offsets of learned PPS landscapes (paper Fig 8)",
                     setup_offsets);

}  // namespace periskin::cli
