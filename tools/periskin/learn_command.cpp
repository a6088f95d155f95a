// `periskin learn`: offline PPS learning from recorded stimulus trajectories.
//
//   periskin learn --events FILE.csv [--params FILE.json] [--preset NAME] --out MODEL
//                  [--histograms FILE.csv] [--ini FILE.ini]
// Writes MODEL (periskin-pps-model JSON), the histograms CSV (default: MODEL's name with
// "_histograms.csv") and optionally the original .ini; prints a JSON summary. The params
// file is {"representation": {...}, "learner": {...}, "geometry": {...}} (each block
// optional, keys as in plugins/pps/README.md). Bad input: exit 2.
#include <filesystem>
#include <iostream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "plugins/pps/events_csv.h"
#include "plugins/pps/json_fields.h"
#include "plugins/pps/model_file.h"
#include "plugins/pps/offset_analysis.h"
#include "plugins/pps/original_ini.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

struct LearnOptions {
  std::string events, params, preset = "paper", out, histograms, ini;
};

pps::RepresentationParams preset_params(const std::string& name) {
  if (name == "paper") return pps::RepresentationParams::paper();
  if (name == "original-2014") return pps::RepresentationParams::original_2014();
  if (name == "original-head") return pps::RepresentationParams::original_head_2d();
  if (name == "distance-only") return pps::RepresentationParams::distance_only();
  throw core::InputError("--preset: expected paper, original-2014, original-head or distance-only, found '" +
                         name + "'");
}

int run_learn(const LearnOptions& o) {
  namespace fs = std::filesystem;
  pps::RepresentationParams rep = preset_params(o.preset);
  pps::LearnerParams learner;
  pps::GeometryParams geometry;
  if (!o.params.empty()) {
    const auto j = pps::parse_json_text(core::read_file(o.params), o.params);
    pps::detail::JsonFields f(j, o.params);
    if (f.has("representation"))
      rep = pps::representation_params_from_json(f.raw("representation"), o.params + ": representation", rep);
    if (f.has("learner"))
      learner = pps::learner_params_from_json(f.raw("learner"), o.params + ": learner", learner);
    if (f.has("geometry"))
      geometry = pps::geometry_params_from_json(f.raw("geometry"), o.params + ": geometry", geometry);
    f.finish();
  }
  const auto events = pps::read_events_csv(o.events);
  pps::PpsModel model = pps::make_single_taxel_model(rep);
  const auto stats = pps::learn_events(model, events, learner, geometry);

  nlohmann::json meta = {{"learned_from", o.events},
                         {"stats", pps::to_json(stats)},
                         {"learner", pps::to_json(learner)},
                         {"geometry", pps::to_json(geometry)}};
  pps::save_model(model, o.out, meta);
  fs::path hist = o.histograms;
  if (hist.empty()) {
    fs::path base = o.out;
    hist = base.parent_path() / (base.stem().string() + "_histograms.csv");
  }
  core::write_file_atomic(hist, pps::histograms_csv(model));
  if (!o.ini.empty()) pps::export_original_ini(model, o.ini);

  nlohmann::json summary = {{"model", o.out}, {"histograms", hist.string()}, {"stats", pps::to_json(stats)}};
  if (rep.modality == pps::Modality::kDistanceTtc) {
    const auto off = pps::taxel_offset(model, 0, 0);
    if (off.valid)
      summary["regression"] = {{"offset_m", off.offset_m}, {"slope_m_per_s", off.slope_m_per_s}, {"width_m", off.width_m}};
  }
  std::cout << summary.dump(1) << "\n";
  return 0;
}

CommandAction setup_learn(CLI::App& app) {
  auto o = std::make_shared<LearnOptions>();
  app.add_option("--events", o->events, "events CSV: event,t,x,y,z,vx,vy,vz,touched (taxel frame, SI)")
      ->required();
  app.add_option("--out", o->out, "model file to write (periskin-pps-model JSON)")->required();
  app.add_option("--params", o->params,
                 "JSON file {\"representation\":{..}, \"learner\":{..}, \"geometry\":{..}}");
  app.add_option("--preset", o->preset, "representation preset: paper (default), original-2014, "
                                        "original-head, distance-only");
  app.add_option("--histograms", o->histograms, "histogram CSV (default: <out stem>_histograms.csv)");
  app.add_option("--ini", o->ini, "also export the original software's .ini format");
  return [o] { return run_learn(*o); };
}

}  // namespace

PERISKIN_CLI_COMMAND("learn", "learn a PPS model offline from recorded stimulus trajectories", setup_learn);

}  // namespace periskin::cli
