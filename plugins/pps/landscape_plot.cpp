#include "plugins/pps/landscape_plot.h"

#include <sstream>

#include "engine/core/atomic_file.h"
#include "engine/core/error.h"
#include "engine/runner/plot_script.h"
#include "plugins/pps/events_csv.h"

namespace periskin::pps {

std::string landscape_grid_csv(const PpsModel& model, int part_index, int taxel_index,
                               int d_nodes, int ttc_nodes) {
  const auto& p = model.params();
  const bool two_d = p.modality == Modality::kDistanceTtc;
  if (!two_d) ttc_nodes = 1;
  d_nodes = std::max(d_nodes, 2);
  std::ostringstream o;
  o.precision(10);
  o << "d,ttc,activation\n";
  for (int k = 0; k < d_nodes; ++k) {
    const double d = p.d_min_m + (p.d_max_m - p.d_min_m) * k / (d_nodes - 1);
    for (int l = 0; l < ttc_nodes; ++l) {
      const double t = two_d ? p.ttc_min_s + (p.ttc_max_s - p.ttc_min_s) * l / std::max(ttc_nodes - 1, 1) : 0.0;
      o << d << ',' << t << ',' << model.activation(part_index, taxel_index, d, t) << '\n';
    }
  }
  return o.str();
}

std::vector<std::filesystem::path> plot_landscape(const PpsModel& model, int part_index,
                                                  int taxel_index, const std::filesystem::path& dir,
                                                  const std::string& title) {
  namespace fs = std::filesystem;
  const auto& part = model.parts().at(part_index);
  const auto& taxel = part.taxels.at(taxel_index);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw core::Error("cannot create " + dir.string() + ": " + ec.message());
  const std::string prefix = part.name + "_" + std::to_string(taxel.id);
  const fs::path grid = dir / (prefix + "_grid.csv");
  const fs::path bins = dir / (prefix + "_bins.csv");
  core::write_file_atomic(grid, landscape_grid_csv(model, part_index, taxel_index));
  // The histogram rows of this taxel only.
  PpsModel one(model.params());
  auto& p1 = one.add_part(part.name, {taxel.id});
  p1.taxels[0].histogram = taxel.histogram;
  core::write_file_atomic(bins, histograms_csv(one));

  const fs::path surface = dir / (prefix + "_surface.png");
  const fs::path heatmap = dir / (prefix + "_heatmap.png");
  const std::string t = !title.empty() ? title
                        : part.name == "taxel" ? "taxel " + std::to_string(taxel.id)
                                               : part.name + " taxel " + std::to_string(taxel.id);
  runner::run_plot_script_or_throw(
      "pps_landscape.py", {"--grid", grid.string(), "--bins", bins.string(), "--surface",
                           surface.string(), "--heatmap", heatmap.string(), "--title", t,
                           "--modality", to_string(model.params().modality)});
  return {surface, heatmap};
}

}  // namespace periskin::pps
