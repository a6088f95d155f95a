// `periskin pps-plot`: draw a taxel's learned landscape (paper Fig 2 style) as PNG.
//
//   periskin pps-plot MODEL --taxel ID [--part NAME] --out DIR
// MODEL: a periskin-pps-model JSON or an original .ini. Writes DIR/<part>_<id>_{grid.csv,
// bins.csv, surface.png, heatmap.png} (see plugins/pps/landscape_plot.h).
#include <iostream>

#include "engine/core/error.h"
#include "plugins/pps/landscape_plot.h"
#include "plugins/pps/model_file.h"
#include "tools/periskin/command.h"

namespace periskin::cli {
namespace {

struct PlotOptions {
  std::string model, part, out;
  int taxel = -1;
};

int run_plot(const PlotOptions& o) {
  const pps::PpsModel model = pps::load_model_any(o.model);
  int pi = -1, ti = -1;
  for (size_t i = 0; i < model.parts().size(); ++i) {
    if (!o.part.empty() && model.parts()[i].name != o.part) continue;
    const int k = model.parts()[i].index_of(o.taxel);
    if (k >= 0) {
      if (pi >= 0)
        throw core::InputError("--taxel " + std::to_string(o.taxel) + " is in several parts of " + o.model +
                               "; choose one with --part");
      pi = static_cast<int>(i);
      ti = k;
    }
  }
  if (pi < 0) {
    std::string have;
    for (const auto& p : model.parts()) {
      have += (have.empty() ? "" : "; ") + p.name + ":";
      for (const auto& t : p.taxels) have += " " + std::to_string(t.id);
    }
    throw core::InputError(o.model + ": no taxel " + std::to_string(o.taxel) +
                           (o.part.empty() ? "" : " in part '" + o.part + "'") + " (taxels: " + have + ")");
  }
  for (const auto& png : pps::plot_landscape(model, pi, ti, o.out)) std::cout << png.string() << "\n";
  return 0;
}

CommandAction setup_plot(CLI::App& app) {
  auto o = std::make_shared<PlotOptions>();
  app.add_option("model", o->model, "model file (.json, or the original .ini)")->required();
  app.add_option("--taxel", o->taxel, "representative taxel id")->required();
  app.add_option("--part", o->part, "skin part (needed when the id is in several parts)");
  app.add_option("--out", o->out, "output folder")->required();
  return [o] { return run_plot(*o); };
}

}  // namespace

PERISKIN_CLI_COMMAND("pps-plot", "draw a taxel's learned PPS landscape (3D surface and heat map, PNG)",
                     setup_plot);

}  // namespace periskin::cli
