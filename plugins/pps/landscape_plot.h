// The learned landscape of one taxel as data (a CSV grid) and as pictures (PNG, like
// paper Fig 2: a 3D surface and a 2D heat map), drawn by tools/plot/pps_landscape.py with
// matplotlib (Debian python3-matplotlib).
//
// Files written into `dir` for taxel <id> of part <part> (prefix "<part>_<id>"):
//   <prefix>_grid.csv      d,ttc,activation on nd x nt nodes spanning the ranges
//                          (1D models: nt = 1, ttc = 0)                     [m, s, 0-1]
//   <prefix>_bins.csv      the histogram CSV rows of this taxel (see events_csv.h)
//   <prefix>_surface.png   3D surface (2D models) or activation curve (1D)
//   <prefix>_heatmap.png   heat map over D x TTC (2D) or eq. 3 bars and curve (1D)
// The script is found at $PERISKIN_TOOLS_DIR/plot/pps_landscape.py, else in the source
// tree's tools/plot/; the interpreter is $PERISKIN_PYTHON, else /usr/bin/python3 when it
// exists, else python3 on PATH.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plugins/pps/pps_model.h"

namespace periskin::pps {

std::string landscape_grid_csv(const PpsModel& model, int part_index, int taxel_index,
                               int d_nodes = 61, int ttc_nodes = 31);

/// Writes the CSVs and runs the script; returns the PNG paths. Throws core::Error when
/// the script fails (the CSVs stay written).
std::vector<std::filesystem::path> plot_landscape(const PpsModel& model, int part_index,
                                                  int taxel_index, const std::filesystem::path& dir,
                                                  const std::string& title = "");

}  // namespace periskin::pps
